#pragma once

// The numbers the GLSL ray marcher shares with C++, read from the very file the shaders
// include (shaders/ray_march_constants.glsl, valid in both languages), so that neither side
// keeps a copy of its own. C++ includes that file only here: its include guard would let a
// first inclusion outside this namespace hide the names from a later one inside it.
namespace voxscope::core::shader {
#include "ray_march_constants.glsl"
}  // namespace voxscope::core::shader
