cmake_minimum_required(VERSION 3.25)
# C as well as C++: ITK's CMake config (its HDF5 module) needs the C compiler.
project(voxscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# -O3 rather than CMake's -O2: GCC 12 vectorises the per-voxel loops (min/max, histogram, the CPU
# ray marcher) only from -O3, and min/max of a 70 MB volume drops from 47 ms to a few ms.
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

option(VOXSCOPE_WERROR "Treat compiler warnings as errors" OFF)
option(VOXSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VOXSCOPE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(VOXSCOPE_FUZZ "Build the libFuzzer targets (clang only; instruments everything)" OFF)

# Every target of ours gets the same warnings; a target opts in with voxscope_warnings(target).
function(voxscope_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
    if(VOXSCOPE_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()

if(VOXSCOPE_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

if(VOXSCOPE_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(EXPAT REQUIRED)  # 3D Slicer presets.xml (core/io/slicer_presets)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)  # the fast CPU renderer's tiles over all cores
find_package(hwy REQUIRED)  # Highway: the fast CPU renderer's SIMD lanes, chosen at run time
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets OpenGLWidgets Test)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# Where the real volumes live (../shared/data beside the checkout); tests skip without it.
set(VOXSCOPE_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of real volumes")

enable_testing()

add_subdirectory(src/core)
add_subdirectory(src/render)
add_subdirectory(src/ui)
add_subdirectory(src/cli)
add_subdirectory(src/app)
add_subdirectory(tests)
if(VOXSCOPE_BUILD_BENCH)
    add_subdirectory(bench)
endif()
if(VOXSCOPE_FUZZ)
    add_subdirectory(fuzz)
endif()
