# render: OpenGL through libepoxy, no Qt. It has no sources until the ray-marcher issue (#3)
# adds them; the target exists now so the layer graph (app -> ui/cli -> render -> core) is fixed.
add_library(voxscope_render INTERFACE)
target_link_libraries(voxscope_render INTERFACE voxscope_core)
