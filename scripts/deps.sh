#!/usr/bin/env bash
# Makes sure every Debian package Voxscope builds, tests and runs with is installed.
# `deps.sh bench` checks only the extra packages of `make bench-compare` (VTK 9.1's Python
# bindings, for scripts/bench_compare.py) instead.
# As root it installs what is missing with apt-get; otherwise it prints the apt-get line and
# fails, so that `make` stops before a confusing compiler or CMake error.
set -euo pipefail

packages=(
    # toolchain
    cmake make g++ pkg-config clang clang-format libclang-rt-14-dev
    # libraries (find_package in CMakeLists.txt)
    qt6-base-dev qt6-base-dev-tools qt6-qpa-plugins libglm-dev libepoxy-dev nlohmann-json3-dev libcli11-dev
    libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libtbb-dev libexpat1-dev libhwy-dev
    # the medical file readers (src/core/io/medical): NRRD and MetaImage, DICOM, NIfTI-1 and -2
    libinsighttoolkit5-dev libgdcm-dev libnifti2-dev libdcmtk-dev
    # OpenGL and EGL, with Mesa's llvmpipe for machines without a GPU
    libegl-dev libgl-dev libgl1-mesa-dri libegl-mesa0
    # a display server for the GUI tests on headless machines
    xvfb xauth
    # the layer check (tests/check_layers.py)
    python3
)
if [[ ${1:-} == bench ]]; then
    packages=(python3-vtk9)
fi

missing=()
for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$package")
    fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if [[ $(id -u) -eq 0 ]]; then
    echo "Installing missing packages: ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
else
    echo "Voxscope needs these Debian packages. Install them with:" >&2
    echo "    sudo apt-get install -y ${missing[*]}" >&2
    exit 1
fi
