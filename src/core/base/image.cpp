#include "core/base/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/base/atomic_file.h"
#include "core/base/check.h"
#include "core/base/input_error.h"

namespace voxscope::core {

void addToMean(Image& mean, const Image& frame, int framesBefore) {
    if (framesBefore == 0) {
        mean = frame;
        return;
    }
    VOXSCOPE_CHECK(mean.width == frame.width && mean.height == frame.height);
    const float weight = 1.0f / float(framesBefore + 1);
    for (std::size_t i = 0; i < mean.pixels.size(); ++i) {
        mean.pixels[i] += (frame.pixels[i] - mean.pixels[i]) * weight;
    }
}

std::uint8_t toByte(float component) {
    const float clamped = std::isnan(component) ? 0.0f : std::clamp(component, 0.0f, 1.0f);
    return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
}

void writePng(const std::filesystem::path& path, const Image& image) {
    std::vector<std::uint8_t> rgba(image.pixels.size() * 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            rgba[4 * i + c] = toByte(image.pixels[i][c]);
        }
    }
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(image.width);
    png.height = png_uint_32(image.height);
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t bytes = 0;
    const bool sized =
        png_image_write_to_memory(&png, nullptr, &bytes, 0, rgba.data(), 0, nullptr) != 0;
    std::string encoded(sized ? bytes : 0, '\0');
    if (!sized ||
        !png_image_write_to_memory(&png, encoded.data(), &bytes, 0, rgba.data(), 0, nullptr)) {
        throw InputError(path.string() +
                         ": expected to encode a PNG, found an error: " + png.message);
    }
    encoded.resize(bytes);
    writeFileAtomically(path, encoded);
}

Image readPng(const std::filesystem::path& path) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str())) {
        throw InputError(path.string() + ": expected a PNG image, found an error: " + png.message);
    }
    png.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
        throw InputError(path.string() + ": expected a PNG image, found an error: " + png.message);
    }
    Image image(int(png.width), int(png.height));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            image.pixels[i][c] = float(rgba[4 * i + c]) / 255.0f;
        }
    }
    return image;
}

}  // namespace voxscope::core
