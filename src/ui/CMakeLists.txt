# ui: Qt Widgets. Edits the core models; draws only through render.
set(CMAKE_AUTOMOC ON)

# Voxscope's own transfer-function presets (the preset gallery), embedded into the binary as the
# shaders are (src/render/CMakeLists.txt): the application finds them wherever it runs.
set(presets_file ${PROJECT_SOURCE_DIR}/presets/voxscope-presets.xml)
set(embedded_presets ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp)
add_custom_command(
    OUTPUT ${embedded_presets}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${presets_file} -DOUTPUT=${embedded_presets}
            -DNAMESPACE=voxscope::ui -DNAME=kVoxscopePresetsXml
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${presets_file} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding presets/voxscope-presets.xml"
    VERBATIM)
add_library(voxscope_ui
    application.cpp
    gradient_opacity_editor.cpp
    load_workflow.cpp
    main_window.cpp
    opengl_support.cpp
    outliner_panel.cpp
    preset_gallery.cpp
    preset_thumbnails.cpp
    properties_panel.cpp
    render_settings_panel.cpp
    iso_value_slider.cpp
    scene_document.cpp
    scene_files.cpp
    series_chooser.cpp
    transfer_function_editor.cpp
    transfer_function_panel.cpp
    transfer_peak_handles.cpp
    transfer_presets.cpp
    user_messages.cpp
    value_axis.cpp
    viewport_widget.cpp
    views/cpu_frame_drawer.cpp
    views/cpu_surface.cpp
    views/cut_overlay.cpp
    views/gl_surface.cpp
    views/legend_overlay.cpp
    views/orientation_overlay.cpp
    views/slice_canvas.cpp
    views/slice_planes_overlay.cpp
    views/view_grid.cpp
    views/view_surface.cpp
    volume_facts.cpp
    volume_fit.cpp
    volume_loader.cpp
    ${embedded_presets}
)
target_include_directories(voxscope_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_ui
    PUBLIC voxscope_render voxscope_core Qt6::Widgets Qt6::OpenGLWidgets)
voxscope_warnings(voxscope_ui)
