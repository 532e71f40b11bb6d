# core: no Qt, no GL. Volumes, loaders, histogram, transfer function and its files.
add_library(voxscope_core
    atomic_file.cpp
    brick_grid.cpp
    gradient_volume.cpp
    camera.cpp
    cpu_rasterizer.cpp
    cpu_ray_marcher.cpp
    downsample.cpp
    histogram.cpp
    image.cpp
    mesh.cpp
    phantom.cpp
    picking.cpp
    primitive_shape.cpp
    raw_loader.cpp
    scene.cpp
    scene_io.cpp
    transfer_function.cpp
    transfer_function_io.cpp
    transform.cpp
    value_domain.cpp
    view_camera.cpp
    volume.cpp
    volume_geometry.cpp
    volume_source.cpp
)
target_include_directories(voxscope_core
    PUBLIC ${PROJECT_SOURCE_DIR}/src
    PRIVATE ${PROJECT_SOURCE_DIR}/shaders)  # ray_march_constants.glsl, shared with the GPU
target_link_libraries(voxscope_core
    PUBLIC glm::glm Threads::Threads
    PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
voxscope_warnings(voxscope_core)
