find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # dicom_pixel_writer.h deflates data sets
include(GoogleTest)

# GPU-free tests of core and cli: they also run under ASan and UBSan (make sanitize).
add_executable(voxscope_unit_tests
    unit/accumulation_test.cpp
    unit/axis_ticks_test.cpp
    unit/atomic_file_test.cpp
    unit/auto_transfer_test.cpp
    unit/brick_grid_test.cpp
    unit/camera_test.cpp
    unit/child_process_test.cpp
    unit/cli_bench_memory_test.cpp
    unit/cli_medical_test.cpp
    unit/cli_test.cpp
    unit/cli_transfer_test.cpp
    unit/transfer_range_test.cpp
    unit/half_opacity_test.cpp
    unit/colour_legend_test.cpp
    unit/cpu_rasterizer_test.cpp
    unit/cpu_ray_marcher_test.cpp
    unit/dicom_multiframe_test.cpp
    unit/dicom_pixel_values_test.cpp
    unit/dicom_series_test.cpp
    unit/dicom_stacks_test.cpp
    unit/dicom_study_test.cpp
    unit/fast_ray_caster_test.cpp
    unit/fast_simd_test.cpp
    unit/foreign_format_test.cpp
    unit/downsample_test.cpp
    unit/frame_pacer_test.cpp
    unit/framing_test.cpp
    unit/gl_object_test.cpp
    unit/gradient_opacity_test.cpp
    unit/gradient_volume_test.cpp
    unit/gpu_limits_test.cpp
    unit/histogram_test.cpp
    unit/image_test.cpp
    unit/isolated_reader_test.cpp
    unit/medical_hostile_test.cpp
    unit/medical_reader_test.cpp
    unit/no_data_test.cpp
    unit/orientation_test.cpp
    unit/patient_placement_test.cpp
    unit/phantom_test.cpp
    unit/picking_test.cpp
    unit/projection_look_test.cpp
    unit/projection_modes_test.cpp
    unit/isosurface_test.cpp
    unit/volume_slice_test.cpp
    unit/visible_picking_test.cpp
    unit/raw_loader_test.cpp
    unit/render_setting_fields_test.cpp
    unit/render_settings_file_test.cpp
    unit/real_data_test.cpp
    unit/scene_io_test.cpp
    unit/scene_test.cpp
    unit/shader_constants_test.cpp
    unit/slicer_presets_test.cpp
    unit/still_frame_test.cpp
    unit/transfer_function_io_test.cpp
    unit/transfer_function_test.cpp
    unit/transfer_look_test.cpp
    unit/transfer_peaks_test.cpp
    unit/view_camera_test.cpp
    unit/view_frame_test.cpp
    unit/volume_cut_test.cpp
    unit/volume_scan_test.cpp
    unit/volume_test.cpp
    unit/voxel_storage_test.cpp
)
target_link_libraries(voxscope_unit_tests PRIVATE
    voxscope_core voxscope_medical_io voxscope_render voxscope_cli nlohmann_json::nlohmann_json
    ZLIB::ZLIB GTest::gmock GTest::gtest_main)
target_compile_definitions(voxscope_unit_tests PRIVATE
    VOXSCOPE_DATA_DIR="${VOXSCOPE_DATA_DIR}"
    VOXSCOPE_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    VOXSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOXSCOPE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
target_include_directories(voxscope_unit_tests PRIVATE common)
voxscope_warnings(voxscope_unit_tests)
gtest_discover_tests(voxscope_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Tests that need an OpenGL context (headless EGL: Mesa's llvmpipe in CI).
add_executable(voxscope_gl_tests
    gl/cli_gpu_test.cpp
    gl/compute_pipeline_test.cpp
    gl/context_test.cpp
    gl/gpu_limits_test.cpp
    gl/gradient_opacity_gpu_test.cpp
    gl/orientation_gpu_test.cpp
    gl/ray_march_program_test.cpp
    gl/results_test.cpp
    gl/scene_renderer_test.cpp
    gl/scene_render_test.cpp
    gl/view_renderer_test.cpp
    gl/volume_renderer_test.cpp
)
target_link_libraries(voxscope_gl_tests PRIVATE
    voxscope_render voxscope_cli voxscope_medical_io nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(voxscope_gl_tests PRIVATE common)
target_compile_definitions(voxscope_gl_tests PRIVATE
    VOXSCOPE_DATA_DIR="${VOXSCOPE_DATA_DIR}"
    VOXSCOPE_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    VOXSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOXSCOPE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
voxscope_warnings(voxscope_gl_tests)
gtest_discover_tests(voxscope_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)

# The layer rule of architecture.md (check_layers.py says what it checks), and a test that the
# check fails on a copy of src/ with each kind of violation planted in it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.includes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
            ${PROJECT_SOURCE_DIR}/src)
add_test(NAME layering.planted_violations
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py
            ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(layering.includes layering.planted_violations PROPERTIES LABELS unit)

# The real executable, end to end: exit codes and the one-line error contract.
add_test(NAME cli.executable
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/executable_test.sh $<TARGET_FILE:voxscope>)
set_tests_properties(cli.executable PROPERTIES LABELS unit)

# Widget tests on the real main window. They need a display: xvfb-run starts a private X
# server for the run (-a picks a free display number).
add_executable(voxscope_ui_tests
    ui/broken_gl_ui_test.cpp
    ui/cpu_views_ui_test.cpp
    ui/downsample_ui_test.cpp
    ui/first_hour_ui_test.cpp
    ui/first_minutes_ui_test.cpp
    ui/gradient_opacity_ui_test.cpp
    ui/main_window_test.cpp
    ui/memory_ui_test.cpp
    ui/preset_gallery_ui_test.cpp
    ui/projection_look_ui_test.cpp
    ui/render_settings_panel_ui_test.cpp
    ui/scene_volume_ui_test.cpp
    ui/slice_views_ui_test.cpp
    ui/ui_test_main.cpp
    ui/transfer_edit_ui_test.cpp
    ui/undo_merge_ui_test.cpp
    ui/unsaved_changes_ui_test.cpp
    ui/volume_layers_ui_test.cpp
    ui/volume_ui_test.cpp
)
target_include_directories(voxscope_ui_tests PRIVATE common)
add_dependencies(voxscope_ui_tests voxscope)  # the tests run the executable
target_link_libraries(voxscope_ui_tests PRIVATE voxscope_ui Qt6::Test GTest::gtest)
target_compile_definitions(voxscope_ui_tests PRIVATE
    VOXSCOPE_BINARY="$<TARGET_FILE:voxscope>"
    VOXSCOPE_DATA_DIR="${VOXSCOPE_DATA_DIR}"
    VOXSCOPE_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    VOXSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOXSCOPE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
voxscope_warnings(voxscope_ui_tests)
find_program(XVFB_RUN xvfb-run REQUIRED)
# Two entries, so that each stays well inside its timeout and they run side by side: the
# memory tests (50 loads each) and everything else.
add_test(NAME ui.main_window
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:voxscope_ui_tests>
        --gtest_filter=-Memory.*)
set_tests_properties(ui.main_window PROPERTIES LABELS ui TIMEOUT 300)
add_test(NAME ui.memory
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:voxscope_ui_tests>
        --gtest_filter=Memory.*)
set_tests_properties(ui.memory PROPERTIES LABELS ui TIMEOUT 300)
# The views where OpenGL 3.3 is missing: Mesa made to offer 3.0 only, and Qt made to offer no
# OpenGL at all (a window with a QOpenGLWidget then crashes inside Qt: the views draw on the CPU).
add_test(NAME ui.opengl_3_0
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:voxscope_ui_tests>
        --gtest_filter=OpenGlMissing.*)
set_tests_properties(ui.opengl_3_0 PROPERTIES LABELS ui TIMEOUT 300
    ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.0")
add_test(NAME ui.opengl_none
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:voxscope_ui_tests>
        --gtest_filter=OpenGlMissing.*)
set_tests_properties(ui.opengl_none PROPERTIES LABELS ui TIMEOUT 300
    ENVIRONMENT "QT_XCB_GL_INTEGRATION=none")

# The monkey: the main window under a fixed-seed random sequence of input for
# VOXSCOPE_MONKEY_SECONDS (default 60), modal dialogs answered by a timer. Its own executable so
# ui.main_window stays quick; under VOXSCOPE_SANITIZE any ASan/UBSan report fails it.
add_executable(voxscope_monkey_tests ui/monkey_test.cpp ui/ui_test_main.cpp)
target_link_libraries(voxscope_monkey_tests PRIVATE voxscope_ui Qt6::Test GTest::gtest)
voxscope_warnings(voxscope_monkey_tests)
add_test(NAME ui.monkey
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:voxscope_monkey_tests>)
set_tests_properties(ui.monkey PROPERTIES LABELS ui TIMEOUT 400)
# The same for 20 s on a platform without OpenGL, where the views draw on the CPU.
add_test(NAME ui.monkey_cpu_views
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:voxscope_monkey_tests>)
set_tests_properties(ui.monkey_cpu_views PROPERTIES LABELS ui TIMEOUT 300
    ENVIRONMENT "QT_XCB_GL_INTEGRATION=none;VOXSCOPE_MONKEY_SECONDS=20")
if(VOXSCOPE_SANITIZE)
    # LeakSanitizer reports in third-party libraries (libdbus), listed and explained there.
    set_tests_properties(ui.main_window ui.memory ui.monkey PROPERTIES
        ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
    set_tests_properties(ui.opengl_3_0 PROPERTIES ENVIRONMENT
        "MESA_GL_VERSION_OVERRIDE=3.0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
    set_tests_properties(ui.monkey_cpu_views PROPERTIES ENVIRONMENT
        "QT_XCB_GL_INTEGRATION=none;VOXSCOPE_MONKEY_SECONDS=20;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
    set_tests_properties(ui.opengl_none PROPERTIES ENVIRONMENT
        "QT_XCB_GL_INTEGRATION=none;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()

# Every test program may open a medical file, and that goes through voxscope-read.
foreach(target voxscope_unit_tests voxscope_gl_tests voxscope_ui_tests voxscope_monkey_tests)
    add_dependencies(${target} voxscope-read)
endforeach()
