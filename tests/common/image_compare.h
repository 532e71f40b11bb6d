#pragma once

// Comparing rendered images as a person would see them: in 8-bit RGB, the PNG's own values.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <string>

#include "core/base/image.h"

namespace voxscope::test {

/// Largest difference of one RGB component, in 8-bit steps.
inline int maxByteDifference(const core::Image& a, const core::Image& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            largest = std::max(largest, std::abs(int(core::toByte(a.pixels[i][c])) -
                                                 int(core::toByte(b.pixels[i][c]))));
        }
    }
    return largest;
}

/// Peak signal-to-noise ratio of the RGB bytes, in dB (infinite for equal images).
inline double psnr(const core::Image& a, const core::Image& b) {
    double squared = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double d = double(core::toByte(a.pixels[i][c])) - core::toByte(b.pixels[i][c]);
            squared += d * d;
        }
    }
    const double mse = squared / (3.0 * double(a.pixels.size()));
    return mse == 0.0 ? std::numeric_limits<double>::infinity()
                      : 10.0 * std::log10(255.0 * 255.0 / mse);
}

/// The smallest rectangle holding every pixel whose alpha is above one half.
struct PixelBounds {
    int left, top, right, bottom;  // inclusive
    int width() const { return right - left + 1; }
    int height() const { return bottom - top + 1; }
};

inline PixelBounds opaqueBounds(const core::Image& image) {
    PixelBounds bounds{image.width, image.height, -1, -1};
    for (int row = 0; row < image.height; ++row) {
        for (int column = 0; column < image.width; ++column) {
            if (image.at(column, row).a > 0.5f) {
                bounds.left = std::min(bounds.left, column);
                bounds.right = std::max(bounds.right, column);
                bounds.top = std::min(bounds.top, row);
                bounds.bottom = std::max(bounds.bottom, row);
            }
        }
    }
    return bounds;
}

/// Writes NAME-actual.png, NAME-expected.png and NAME-diff.png (|difference| x 8, so small
/// errors show) into the test output folder, for a person to look at after a failure.
inline std::filesystem::path writeComparison(const std::string& name, const core::Image& actual,
                                             const core::Image& expected) {
    const std::filesystem::path folder(VOXSCOPE_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(folder);
    core::Image diff(actual.width, actual.height);
    for (std::size_t i = 0; i < diff.pixels.size(); ++i) {
        const glm::vec3 d = glm::abs(glm::vec3(actual.pixels[i]) - glm::vec3(expected.pixels[i]));
        diff.pixels[i] = glm::vec4(glm::min(d * 8.0f, glm::vec3(1.0f)), 1.0f);
    }
    const auto opaque = [](core::Image image) {
        for (auto& pixel : image.pixels) {
            pixel.a = 1.0f;
        }
        return image;
    };
    core::writePng(folder / (name + "-actual.png"), opaque(actual));
    core::writePng(folder / (name + "-expected.png"), opaque(expected));
    core::writePng(folder / (name + "-diff.png"), diff);
    return folder;
}

}  // namespace voxscope::test
