# voxscope-read: the medical readers in a process of their own (core/io/isolated_reader.h starts
# it), beside the voxscope executable, where the parent looks for it first.
add_executable(voxscope-read voxscope_read.cpp)
target_link_libraries(voxscope-read PRIVATE voxscope_medical_io voxscope_core)
set_target_properties(voxscope-read PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
voxscope_warnings(voxscope-read)
