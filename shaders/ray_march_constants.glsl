// Constants shared by the GLSL ray marcher and the CPU reference (src/core/cpu/cpu_ray_marcher.cpp).
// Every line is valid GLSL and valid C++, so both read the very same numbers.
#ifndef VOXSCOPE_RAY_MARCH_CONSTANTS
#define VOXSCOPE_RAY_MARCH_CONSTANTS

// Front-to-back marching stops once the accumulated opacity reaches this.
const float kTerminationAlpha = 0.99;

// Below this gradient length a sample has no surface direction and is left unshaded. Unit: the
// transfer function's value domain (high - low = 1) per voxel; an 8-bit step of 1 between
// neighbours at h = 1 gives 1 / 510, about 2e-3.
const float kMinGradientLength = 1.0e-3;

// The transfer function's entry count, and the largest entry index as a float.
const float kTransferEntries = 256.0;
const float kLastTransferEntry = 255.0;

// Voxels per side of an empty-space-skipping brick (core::BrickGrid::kBrickSize).
const float kBrickVoxels = 8.0;

#endif
