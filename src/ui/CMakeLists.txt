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
    document/scene_document.cpp
    document/scene_document_views.cpp
    document/scene_document_volume.cpp
    document/scene_files.cpp
    document/volume_facts.cpp
    document/volume_layer.cpp
    loading/load_workflow.cpp
    loading/series_chooser.cpp
    loading/volume_fit.cpp
    loading/volume_loader.cpp
    panels/iso_value_slider.cpp
    panels/outliner_panel.cpp
    panels/properties_panel.cpp
    panels/render_settings_panel.cpp
    shell/application.cpp
    shell/help_menu.cpp
    shell/main_window.cpp
    shell/main_window_status.cpp
    shell/opengl_support.cpp
    shell/user_messages.cpp
    transfer/gradient_opacity_editor.cpp
    transfer/preset_gallery.cpp
    transfer/preset_thumbnails.cpp
    transfer/transfer_function_editor.cpp
    transfer/transfer_function_panel.cpp
    transfer/transfer_peak_handles.cpp
    transfer/transfer_presets.cpp
    transfer/value_axis.cpp
    views/cpu_frame_drawer.cpp
    views/cpu_surface.cpp
    views/cut_overlay.cpp
    views/gl_surface.cpp
    views/interaction/camera_navigation.cpp
    views/interaction/crosshair_pick.cpp
    views/interaction/cut_handles.cpp
    views/interaction/interaction_list.cpp
    views/interaction/node_manipulator.cpp
    views/interaction/peak_pick.cpp
    views/interaction/slice_commands.cpp
    views/interaction/slice_crosshair_drag.cpp
    views/interaction/slice_ruler.cpp
    views/interaction/slice_stepping.cpp
    views/interaction/slice_windowing.cpp
    views/legend_overlay.cpp
    views/orientation_overlay.cpp
    views/slice_canvas.cpp
    views/slice_planes_overlay.cpp
    views/slice_selector.cpp
    views/slice_view.cpp
    views/view_grid.cpp
    views/view_key_router.cpp
    views/view_surface.cpp
    views/viewport_widget.cpp
    ${embedded_presets}
)
target_include_directories(voxscope_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(voxscope_ui
    PUBLIC voxscope_render voxscope_core Qt6::Widgets Qt6::OpenGLWidgets)
voxscope_warnings(voxscope_ui)
# Help > About names the versions of the medical readers' libraries; only their numbers are
# taken here (their headers stay in core/io/medical).
find_package(ITK QUIET CONFIG)
find_package(GDCM QUIET CONFIG)
set_source_files_properties(shell/help_menu.cpp PROPERTIES COMPILE_DEFINITIONS
    "VOXSCOPE_ITK_VERSION=\"${ITK_VERSION}\";VOXSCOPE_GDCM_VERSION=\"${GDCM_VERSION}\"")
