# cli: the info, render, bench and slice commands. No Qt widgets.
add_library(voxscope_cli
    bench_command.cpp
    cli_main.cpp
    frame_renderer.cpp
    info_command.cpp
    job_look.cpp
    look_options.cpp
    render_command.cpp
    render_options.cpp
    scene_frame_source.cpp
    slice_command.cpp
)
target_include_directories(voxscope_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_cli
    PUBLIC voxscope_core CLI11::CLI11
    PRIVATE voxscope_render nlohmann_json::nlohmann_json)
voxscope_warnings(voxscope_cli)
