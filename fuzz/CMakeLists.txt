# libFuzzer targets for everything that reads outside input (issue 8). Configure with clang and
# -DVOXSCOPE_FUZZ=ON (make fuzz does): the whole build then carries the fuzzer's coverage
# instrumentation with ASan and UBSan.
foreach(target raw_loader transfer_function scene)
    add_executable(fuzz_${target} ${target}_fuzzer.cpp)
    target_link_libraries(fuzz_${target} PRIVATE voxscope_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    voxscope_warnings(fuzz_${target})
endforeach()
