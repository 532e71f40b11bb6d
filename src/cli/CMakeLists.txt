# cli: the info, render and bench commands. No Qt widgets.
add_library(voxscope_cli
    cli_main.cpp
    info_command.cpp
)
target_include_directories(voxscope_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_cli
    PUBLIC voxscope_core
    PRIVATE voxscope_render nlohmann_json::nlohmann_json CLI11::CLI11)
voxscope_warnings(voxscope_cli)
