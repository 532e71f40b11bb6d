// The fraction in [0, 1) by which jitter moves the first sample of pixel (column, row), row 0
// at the top: a fixed integer hash, so jittered pictures are reproducible. The one copy of it:
// the shaders include this file, and so does src/core/cpu/cpu_ray_marcher.cpp (where uint is
// an alias of unsigned), which makes it core::jitterFraction. Valid GLSL and valid C++.
//
// A few rounds of an integer mix (as in PCG's output function), 24 bits kept: float(h >> 8)
// and the division by 2^24 are exact in either language.
float jitterFraction(uint column, uint row) {
    uint h = column * 1973u + row * 9277u + 26699u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) / 16777216.0;
}
