# core: no Qt, no GL. Volumes, loaders, histogram, transfer function and its files.
add_library(voxscope_core
    atomic_file.cpp
    histogram.cpp
    phantom.cpp
    raw_loader.cpp
    transfer_function.cpp
    transfer_function_io.cpp
    value_domain.cpp
    volume.cpp
    volume_source.cpp
)
target_include_directories(voxscope_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
voxscope_warnings(voxscope_core)
