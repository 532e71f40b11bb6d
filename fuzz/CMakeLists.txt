# libFuzzer targets for everything that reads outside input (issue 8). Configure with clang and
# -DVOXSCOPE_FUZZ=ON (make fuzz does): the whole build then carries the fuzzer's coverage
# instrumentation with ASan and UBSan.
foreach(target raw_loader transfer_function slicer_presets scene)
    add_executable(fuzz_${target} ${target}_fuzzer.cpp)
    target_link_libraries(fuzz_${target} PRIVATE voxscope_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    voxscope_warnings(fuzz_${target})
endforeach()

# The medical readers (issue 15): one target per format, one source, the extension that picks
# the reader compiled in.
foreach(format nrrd metaimage nifti dicom)
    set(extension_nrrd ".nrrd")
    set(extension_metaimage ".mha")
    set(extension_nifti ".nii")
    set(extension_dicom ".dcm")
    add_executable(fuzz_${format}_reader medical_reader_fuzzer.cpp)
    target_compile_definitions(fuzz_${format}_reader PRIVATE
        FUZZ_FORMAT_EXTENSION="${extension_${format}}")
    target_link_libraries(fuzz_${format}_reader PRIVATE voxscope_core voxscope_medical_io)
    target_link_options(fuzz_${format}_reader PRIVATE -fsanitize=fuzzer)
    voxscope_warnings(fuzz_${format}_reader)
endforeach()
# The DICOM target reads through the child process (medical_reader_fuzzer.cpp says why).
target_compile_definitions(fuzz_dicom_reader PRIVATE FUZZ_ISOLATED)
add_dependencies(fuzz_dicom_reader voxscope-read)
