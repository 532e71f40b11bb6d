# core: no Qt, no GL. One library in rooms by concern (architecture.md):
#   base/      errors, checks, the RGBA image and its PNG file
#   volume/    the volume, its geometry, histogram, gradients, bricks, downsampling, phantoms
#   io/        files: raw volumes, transfer functions (ParaView JSON, Slicer XML presets), scenes,
#              atomic writes
#   transfer/  the transfer function, the value range it spans, the automatic function
#   scene/     the scene graph, primitives, meshes, picking, cameras, framing, render settings,
#              what a view draws (view_frame.h)
#   cpu/       the CPU reference ray marcher (the oracle), the fast CPU ray caster (tested
#              against it), the primitives' rasteriser, and a view's frame drawn with them
add_library(voxscope_core
    base/atomic_file.cpp
    base/axis_ticks.cpp
    base/image.cpp
    base/input_error.cpp
    base/voxel_memory.cpp
    cpu/cpu_rasterizer.cpp
    cpu/cpu_ray_marcher.cpp
    cpu/cpu_view_layers.cpp
    cpu/fast/fast_march.cpp
    cpu/fast/fast_mip.cpp
    cpu/fast/fast_ray_caster.cpp
    cpu/fast/fast_simd.cpp
    cpu/fast/fast_skip_tables.cpp
    cpu/fast/fast_tables.cpp
    cpu/pixel_rays.cpp
    cpu/projection_look.cpp
    cpu/ray_queries.cpp
    cpu/slice_image.cpp
    cpu/volume_scene.cpp
    io/child_process.cpp
    io/foreign_format.cpp
    io/isolated_reader.cpp
    io/raw_loader.cpp
    io/reader_channel.cpp
    io/reader_protocol.cpp
    io/render_settings_json.cpp
    io/scene_io.cpp
    io/slicer_presets.cpp
    io/transfer_function_io.cpp
    io/transfer_look.cpp
    io/volume_source.cpp
    scene/camera.cpp
    scene/frame_pacer.cpp
    scene/framing.cpp
    scene/mesh.cpp
    scene/patient_placement.cpp
    scene/picking.cpp
    scene/primitive_shape.cpp
    scene/render_setting_fields.cpp
    scene/render_settings.cpp
    scene/scene.cpp
    scene/still_frame.cpp
    scene/transform.cpp
    scene/view_camera.cpp
    scene/view_frame.cpp
    scene/volume_cut.cpp
    transfer/auto_transfer.cpp
    transfer/brick_occupancy.cpp
    transfer/colour_legend.cpp
    transfer/gradient_opacity.cpp
    transfer/transfer_function.cpp
    transfer/transfer_peaks.cpp
    volume/brick_grid.cpp
    volume/downsample.cpp
    volume/gradient_volume.cpp
    volume/histogram.cpp
    volume/phantom.cpp
    volume/value_domain.cpp
    volume/volume.cpp
    volume/volume_scan.cpp
    volume/volume_geometry.cpp
    volume/volume_slice.cpp
)
target_include_directories(voxscope_core
    # shaders/: the files valid in C++ too (ray_march_constants.glsl through
    # core/base/shader_constants.h, a public header; jitter_fraction.glsl), shared with the GPU.
    PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(voxscope_core
    PUBLIC glm::glm Threads::Threads
    PRIVATE nlohmann_json::nlohmann_json PNG::PNG TBB::tbb EXPAT::EXPAT hwy::hwy)
voxscope_warnings(voxscope_core)
# The SIMD lanes must round as the scalar path does: no fused multiply-adds where the compiler
# would contract them (the AVX2 and AVX-512 targets have FMA).
set_source_files_properties(cpu/fast/fast_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# io/medical: the medical readers behind core::openVolume. A library of its own so that only its
# files see ITK; it uses core (Volume, InputError) and core's openVolume uses it, a cycle CMake
# allows between static libraries.
add_subdirectory(io/medical)
target_link_libraries(voxscope_core PRIVATE voxscope_medical_io)
# The reader's child process, and where the parent finds it when not beside the executable.
add_subdirectory(io/medical/child)
set_source_files_properties(io/isolated_reader.cpp PROPERTIES COMPILE_DEFINITIONS
    "VOXSCOPE_READER_BUILD_PATH=\"$<TARGET_FILE:voxscope-read>\"")
