// The fraction in [0, 1) by which jitter moves the first sample of pixel (column, row), row 0
// at the top, in frame `frame` of an accumulation (0 for a single picture): a fixed integer
// hash, so jittered pictures are reproducible. The one copy of it:
// the shaders include this file, and so does src/core/cpu/cpu_ray_marcher.cpp (where uint is
// an alias of unsigned), which makes it core::jitterFraction. Valid GLSL and valid C++.
//
// A few rounds of an integer mix (as in PCG's output function), 24 bits kept: float(h >> 8)
// and the division by 2^24 are exact in either language. Each further frame adds 2^32 over the
// golden ratio (a Weyl sequence, wrapping as uint does in both): frame k's fraction is the
// first one plus k * 0.618... (mod 1), so any run of consecutive frames spreads every pixel's
// samples evenly over the step, and their average converges on the fine-step integral.
float jitterFraction(uint column, uint row, uint frame) {
    uint h = column * 1973u + row * 9277u + 26699u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    h += frame * 0x9e3779b9u;
    return float(h >> 8) / 16777216.0;
}
