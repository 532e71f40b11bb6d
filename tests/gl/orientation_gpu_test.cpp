// The orientation scan's four storages (tests/common/orientation_scan.h) on the GPU: the
// mirrored ones (NIfTI in LAS, the sagittal DICOM series) turn the proxy box's winding over,
// and must still show the same picture as the NRRD stored along LPS, and as the CPU reference.
// From outside, the box's front and back faces cover the same pixels; from inside (distance
// 0.2), only the back faces are drawn, and a mirror culls the wrong ones unless it is told.
#include <gtest/gtest.h>

#include "cli/render_command.h"
#include "core/io/volume_source.h"
#include "image_compare.h"
#include "orientation_scan.h"

namespace voxscope::cli {
namespace {

core::Image render(const std::filesystem::path& source, Renderer renderer, float azimuth,
                   float elevation, float distance) {
    RenderJob job;
    job.renderer = renderer;
    job.width = job.height = 96;
    job.camera.azimuthDeg = azimuth;
    job.camera.elevationDeg = elevation;
    job.camera.distance = distance;
    job.settings.stepVoxels = 0.25f;
    job.settings.gradients = core::Gradients::OnTheFly;  // exact under a mirror (see the unit test)
    return renderImage(job, core::openVolume(source.string()), core::TransferFunction());
}

TEST(OrientationOnGpu, FourStoragesOfOneScanRenderTheSame) {
    const test::ScratchDir dir;
    const std::vector<std::filesystem::path> storages = test::orientation::writeAllStorages(dir);
    struct View {
        float azimuth, elevation, distance;
    };
    // The last view stands inside the box, looking at the marked corner.
    for (const auto& [azimuth, elevation, distance] :
         {View{0.0f, 0.0f, 3.2f}, View{90.0f, 0.0f, 3.2f}, View{135.0f, -35.0f, 0.2f}}) {
        const core::Image lps = render(storages[0], Renderer::Gpu, azimuth, elevation, distance);
        EXPECT_GT(
            test::psnr(lps, render(storages[0], Renderer::Reference, azimuth, elevation, distance)),
            40.0);
        for (const auto& storage : storages) {
            const core::Image image = render(storage, Renderer::Gpu, azimuth, elevation, distance);
            const double db = test::psnr(image, lps);
            if (db <= 40.0) {
                test::writeComparison("orientation-gpu-" + storage.filename().string(), image, lps);
            }
            EXPECT_GT(db, 40.0) << storage.filename() << " at azimuth " << azimuth << ", distance "
                                << distance;
        }
    }
}

}  // namespace
}  // namespace voxscope::cli
