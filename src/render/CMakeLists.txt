# render: OpenGL 3.3 core through libepoxy, EGL for headless contexts. No Qt.
add_library(voxscope_render
    gl_object.cpp
    headless_context.cpp
)
target_include_directories(voxscope_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_render PUBLIC voxscope_core PkgConfig::EPOXY)
voxscope_warnings(voxscope_render)
