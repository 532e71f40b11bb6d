# render: OpenGL 3.3 core through libepoxy, EGL for headless contexts. No Qt.

# The shader files, embedded into the binary at build time (render/shader_library.h).
file(GLOB shader_files CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/shaders/*.glsl ${PROJECT_SOURCE_DIR}/shaders/*.vert
    ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.comp)
set(embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" shader_file_list "${shader_files}")  # one argument for the script
add_custom_command(
    OUTPUT ${embedded_shaders}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_shaders} "-DINPUTS=${shader_file_list}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
    DEPENDS ${shader_files} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
    COMMENT "Embedding shaders"
    VERBATIM)

add_library(voxscope_render
    frame.cpp
    frame_average.cpp
    gl_object.cpp
    gl_state_scope.cpp
    gpu_limits.cpp
    headless_context.cpp
    headless_volume_renderer.cpp
    offscreen_target.cpp
    ray_march_program.cpp
    scene_frame.cpp
    scene_renderer.cpp
    shader_library.cpp
    shader_program.cpp
    shared_volume.cpp
    volume_renderer.cpp
    view_renderer.cpp
    volume_textures.cpp
    ${embedded_shaders}
)
target_include_directories(voxscope_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_render PUBLIC voxscope_core PkgConfig::EPOXY PRIVATE ${CMAKE_DL_LIBS})
voxscope_warnings(voxscope_render)
# keepGlDriverLoaded works around LeakSanitizer, so only sanitizer builds pin the GL driver.
if(VOXSCOPE_SANITIZE)
    target_compile_definitions(voxscope_render PRIVATE VOXSCOPE_SANITIZE)
endif()
