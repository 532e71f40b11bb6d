// Constants shared by the GLSL ray marcher and C++: the CPU reference (src/core/cpu), core's
// transfer function and bricks, and render::VolumeRenderer, which compiles the shaders and
// binds their textures. Every line is valid GLSL (3.30 and 4.30) and valid C++, so both read
// the very same numbers. C++ includes this file only through core/base/shader_constants.h,
// which puts the names in namespace voxscope::core::shader.
#ifndef VOXSCOPE_RAY_MARCH_CONSTANTS
#define VOXSCOPE_RAY_MARCH_CONSTANTS

// Front-to-back marching stops once the accumulated opacity reaches this.
const float kTerminationAlpha = 0.99;

// Below this gradient length a sample has no surface direction and is left unshaded. Unit: the
// transfer function's value domain (high - low = 1) per voxel; an 8-bit step of 1 between
// neighbours at h = 1 gives 1 / 510, about 2e-3.
const float kMinGradientLength = 1.0e-3;

// The transfer function's entry count (core::kTransferEntryCount), and as floats for the
// lookup: the 1D texture's width and the largest entry index.
const int kTransferEntryCount = 256;
const float kTransferEntries = float(kTransferEntryCount);
const float kLastTransferEntry = float(kTransferEntryCount - 1);

// Entries of the gradient-opacity table (core::GradientOpacity::kEntryCount), which the shader
// holds as kGradientOpacityEntryCount / 4 vec4s of uniforms.
const int kGradientOpacityEntryCount = 256;
const float kLastGradientOpacityEntry = float(kGradientOpacityEntryCount - 1);

// Voxels per side of an empty-space-skipping brick (core::BrickGrid::kBrickSize).
const int kBrickSize = 8;
const float kBrickVoxels = float(kBrickSize);

// The values render::VolumeRenderer defines VOXSCOPE_MODE and VOXSCOPE_COMPOSITING to, for
// core::RenderMode and core::Compositing (switches, not uniforms: ray_march.glsl says why).
const int kModeDvr = 0;
const int kModeMip = 1;
const int kModeMinip = 2;
const int kModeAverage = 3;
const int kModeIso = 4;
const int kCompositingFrontToBack = 0;
const int kCompositingBackToFront = 1;

// The texture units render::VolumeRenderer binds the ray marcher's textures to. GLSL 3.30 has
// no layout(binding = ...), so the renderer also sets each sampler uniform to its unit; the
// compute pipeline's target image gets its image unit the same way.
const int kVolumeTextureUnit = 0;
const int kTransferTextureUnit = 1;
const int kSceneDepthUnit = 2;
const int kOccupancyTextureUnit = 3;
const int kBrickRangeTextureUnit = 4;
const int kGradientTextureUnit = 5;
const int kTargetImageUnit = 0;

#endif
