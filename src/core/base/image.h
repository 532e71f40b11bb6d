#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/vec4.hpp>
#include <vector>

namespace voxscope::core {

/// An RGBA image of floats in [0, 1], row 0 at the top (PNG order, contracts section 1).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;

    Image() = default;
    Image(int w, int h, glm::vec4 fill = glm::vec4(0.0f))
        : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), fill) {}

    glm::vec4& at(int column, int row) { return pixels[std::size_t(row) * width + column]; }
    const glm::vec4& at(int column, int row) const {
        return pixels[std::size_t(row) * width + column];
    }
};

/// Folds `frame` into `mean`, the average of `framesBefore` frames so far, so that it becomes the
/// average of all of them (every frame weighs the same; a running mean needs no sum image).
/// With framesBefore 0, mean becomes a copy of frame. Both must be the same size then.
void addToMean(Image& mean, const Image& frame, int framesBefore);

/// A component in [0, 1] as the nearest 8-bit value (clamped).
std::uint8_t toByte(float component);

/// Writes an 8-bit RGBA PNG, atomically (writeFileAtomically). Throws InputError on failure.
void writePng(const std::filesystem::path& path, const Image& image);
/// Reads any PNG as 8-bit RGBA. Throws InputError naming the file on failure.
Image readPng(const std::filesystem::path& path);

}  // namespace voxscope::core
