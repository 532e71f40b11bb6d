# ui: Qt Widgets. Edits the core models; draws only through render.
set(CMAKE_AUTOMOC ON)
add_library(voxscope_ui
    application.cpp
    cpu_frame_drawer.cpp
    cpu_share.cpp
    gl_view_canvas.cpp
    gpu_share.cpp
    main_window.cpp
    opengl_support.cpp
    outliner_panel.cpp
    properties_panel.cpp
    render_settings_panel.cpp
    scene_document.cpp
    transfer_function_editor.cpp
    transfer_function_panel.cpp
    viewport_widget.cpp
    volume_fit.cpp
    volume_loader.cpp
)
target_include_directories(voxscope_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_ui
    PUBLIC voxscope_render voxscope_core Qt6::Widgets Qt6::OpenGLWidgets)
voxscope_warnings(voxscope_ui)
