# The medical file readers: the only target that sees ITK, GDCM, DCMTK and libnifti2. Its public
# header (medical_reader.h) includes none of them; itk_file_reader.cpp is the only file that
# includes ITK, dicom_series_reader.cpp (the stack's images) and dicom_pixel_decoding.cpp
# (pixels) the only ones with GDCM, dicom_folder_scan.cpp the only one with DCMTK (its header
# reads stop at the pixel data and leave long values in the file), nifti_file_reader.cpp the
# only one with NIfTI (ITK's own NIfTI library exports the same C symbols as libnifti2, so
# ITKIONIFTI is deliberately not linked: libnifti2 reads NIfTI-1 and NIfTI-2 alike).
find_package(ITK 5.2 REQUIRED COMPONENTS ITKIOImageBase ITKIONRRD ITKIOMeta)
find_package(GDCM REQUIRED)
find_package(DCMTK REQUIRED CONFIG)
# Debian 12's NIFTIConfig.cmake names /usr/lib/libznz.so.3.0.0, which the package installs
# elsewhere, so libnifti2 is found by hand.
find_path(NIFTI2_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
find_package(ZLIB REQUIRED)

add_library(voxscope_medical_io STATIC
    deflate_check.cpp
    dicom_folder_scan.cpp
    dicom_pixel_decoding.cpp
    dicom_series.cpp
    dicom_series_reader.cpp
    dicom_stacks.cpp
    header_scan.cpp
    itk_file_reader.cpp
    medical_reader.cpp
    nifti_file_reader.cpp
    pixel_cells.cpp
    regular_file.cpp
    size_guard.cpp
    voxel_storage.cpp
)
# The third-party headers as system headers: their warnings are not ours to fix.
target_include_directories(voxscope_medical_io SYSTEM PRIVATE ${ITK_INCLUDE_DIRS} ${NIFTI2_INCLUDE_DIR})
target_link_libraries(voxscope_medical_io
    PUBLIC voxscope_core
    PRIVATE ${ITK_LIBRARIES} gdcmMSFF DCMTK::dcmdata DCMTK::oflog ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY}
    ZLIB::ZLIB)
voxscope_warnings(voxscope_medical_io)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Debian's ITK headers accept only GCC: cmake/itk_clang_prelude.h says why and how.
    set_source_files_properties(itk_file_reader.cpp PROPERTIES COMPILE_OPTIONS
        "-include;${PROJECT_SOURCE_DIR}/cmake/itk_clang_prelude.h;-Wno-builtin-macro-redefined")
endif()
