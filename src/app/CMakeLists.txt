add_executable(voxscope main.cpp)
target_link_libraries(voxscope PRIVATE voxscope_cli voxscope_ui)
set_target_properties(voxscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
voxscope_warnings(voxscope)
# Medical files are read by voxscope-read, which the application finds beside itself.
add_dependencies(voxscope voxscope-read)
