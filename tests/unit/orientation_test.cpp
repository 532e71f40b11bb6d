// One small scan stored four ways (tests/common/orientation_scan.h). Each goes through its
// own reader (ITK, ITK, libnifti2, GDCM) and the CLI's renderer, and all four must give the
// same picture with the marked corner where section 5's world axes put it.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "cli/render_command.h"
#include "core/io/volume_source.h"
#include "image_compare.h"
#include "orientation_scan.h"

namespace voxscope::cli {
namespace {

using test::ScratchDir;
using test::orientation::writeAllStorages;

core::Image render(const std::filesystem::path& source, float azimuth) {
    RenderJob job;
    job.renderer = Renderer::Reference;
    job.width = job.height = 96;
    job.camera.azimuthDeg = azimuth;
    job.settings.stepVoxels = 0.25f;
    // Central differences of the voxels themselves: a flipped storage negates them exactly.
    // The precomputed RGBA8 gradients do not quite (a zero component decodes as +1/255, the
    // same on either side of a mirror), which moves a highlight edge by up to 9/255.
    job.settings.gradients = core::Gradients::OnTheFly;
    const core::Volume volume = core::openVolume(source.string());
    return renderImage(job, volume, core::TransferFunction());
}

// Where the bright corner block shows: the centroid of the pixels brighter than half the
// brightest, as fractions of the picture's width and height (0, 0 the top left).
glm::vec2 brightCentroid(const core::Image& image) {
    const auto brightness = [](glm::vec4 pixel) { return pixel.r + pixel.g + pixel.b; };
    float brightest = 0.0f;
    for (const glm::vec4& pixel : image.pixels) {
        brightest = std::max(brightest, brightness(pixel));
    }
    glm::vec2 sum(0.0f);
    int count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (brightness(image.pixels[std::size_t(y) * image.width + x]) > 0.5f * brightest) {
                sum += glm::vec2(x + 0.5f, y + 0.5f);
                ++count;
            }
        }
    }
    return sum / float(count) / glm::vec2(image.width, image.height);
}

void expectCornerIn(const core::Image& image, bool left, bool top, const char* view) {
    const glm::vec2 at = brightCentroid(image);
    EXPECT_EQ(at.x < 0.5f, left) << view << ": the corner block's centroid at x " << at.x;
    EXPECT_EQ(at.y < 0.5f, top) << view << ": the corner block's centroid at y " << at.y;
}

TEST(Orientation, FourStoragesOfOneScanRenderTheSame) {
    const ScratchDir dir;
    const std::vector<std::filesystem::path> storages = writeAllStorages(dir);
    for (float azimuth : {0.0f, 90.0f, 35.0f}) {
        const core::Image first = render(storages[0], azimuth);
        for (const auto& storage : storages) {
            const core::Image image = render(storage, azimuth);
            if (test::maxByteDifference(image, first) > 1) {
                test::writeComparison("orientation-" + storage.filename().string() + "-" +
                                          std::to_string(int(azimuth)),
                                      image, first);
            }
            EXPECT_LE(test::maxByteDifference(image, first), 1)
                << storage.filename() << " against " << storages[0].filename() << " at azimuth "
                << azimuth << " (PSNR " << test::psnr(image, first) << " dB)";
        }
    }
}

TEST(Orientation, TheMarkedCornerIsWhereSectionFiveSaysOnEveryStorage) {
    const ScratchDir dir;
    for (const auto& storage : writeAllStorages(dir)) {
        SCOPED_TRACE(storage.filename().string());
        // Anterior view: the patient's right on the image left, superior up.
        expectCornerIn(render(storage, 0.0f), true, true, "anterior");
        // Left lateral view: anterior on the image left, superior up.
        expectCornerIn(render(storage, 90.0f), true, true, "left lateral");
        // Posterior view: the patient's right on the image right.
        expectCornerIn(render(storage, 180.0f), false, true, "posterior");
    }
}

// `voxscope info image3.dcm` in the series' own folder: a bare file name has an empty
// parent_path, which is the current folder (it was refused as an unlistable folder).
TEST(Orientation, ADicomFileNamedWithoutItsFolderOpensItsSeries) {
    const ScratchDir dir;
    const std::filesystem::path folder = test::orientation::writeDicomSeries(dir);
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::current_path(folder);
    const core::Volume volume = core::openVolume("image3.dcm");
    std::filesystem::current_path(before);
    EXPECT_EQ(volume.dims(), glm::ivec3(6, 5, 8));
}

}  // namespace
}  // namespace voxscope::cli
