find_package(benchmark REQUIRED)

add_executable(voxscope_core_bench load_bench.cpp)
target_link_libraries(voxscope_core_bench PRIVATE voxscope_core benchmark::benchmark)
add_dependencies(voxscope_core_bench voxscope-read)
target_compile_definitions(voxscope_core_bench PRIVATE VOXSCOPE_DATA_DIR="${VOXSCOPE_DATA_DIR}")
voxscope_warnings(voxscope_core_bench)

# Whole-volume passes against a plain memcpy of the same bytes.
add_executable(voxscope_pass_bench pass_bench.cpp)
target_link_libraries(voxscope_pass_bench PRIVATE voxscope_core benchmark::benchmark)
target_compile_definitions(voxscope_pass_bench PRIVATE VOXSCOPE_DATA_DIR="${VOXSCOPE_DATA_DIR}")
voxscope_warnings(voxscope_pass_bench)

# Voxscope's DICOM series reader against ITK's ImageSeriesReader (scripts/dicom_load_compare.sh).
# A tool, not the application, so it may link ITK's GDCM IO itself; not a test, so ctest never
# runs it.
find_package(ITK 5.2 REQUIRED COMPONENTS ITKIOGDCM ITKIOImageBase)
add_executable(voxscope_dicom_load_compare dicom_load_compare.cpp)
target_include_directories(voxscope_dicom_load_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_include_directories(voxscope_dicom_load_compare SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(voxscope_dicom_load_compare PRIVATE voxscope_core voxscope_medical_io
    ${ITK_LIBRARIES})
add_dependencies(voxscope_dicom_load_compare voxscope-read)
voxscope_warnings(voxscope_dicom_load_compare)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Debian's ITK headers accept only GCC: cmake/itk_clang_prelude.h says why and how.
    set_source_files_properties(dicom_load_compare.cpp PROPERTIES COMPILE_OPTIONS
        "-include;${PROJECT_SOURCE_DIR}/cmake/itk_clang_prelude.h;-Wno-builtin-macro-redefined")
endif()

# Header speed of the DICOM folder scan against ITK's GDCMSeriesFileNames on 1000 images.
add_executable(voxscope_dicom_scan_bench dicom_scan_bench.cpp)
target_include_directories(voxscope_dicom_scan_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_include_directories(voxscope_dicom_scan_bench SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(voxscope_dicom_scan_bench PRIVATE voxscope_core voxscope_medical_io
    ${ITK_LIBRARIES} benchmark::benchmark)
voxscope_warnings(voxscope_dicom_scan_bench)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set_source_files_properties(dicom_scan_bench.cpp PROPERTIES COMPILE_OPTIONS
        "-include;${PROJECT_SOURCE_DIR}/cmake/itk_clang_prelude.h;-Wno-builtin-macro-redefined")
endif()
