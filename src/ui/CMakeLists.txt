# ui: Qt Widgets. It has no sources until the modelling-application issue (#4) adds them.
add_library(voxscope_ui INTERFACE)
target_link_libraries(voxscope_ui INTERFACE voxscope_render voxscope_core)
