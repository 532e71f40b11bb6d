// The compute pipeline (volume.comp) marches the same rays with the same GLSL as the fragment
// pipeline, so every picture must be byte for byte the same: both blend premultiplied colour
// over the target the same way and round once to 8 bits.
#include <gtest/gtest.h>

#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "core/io/raw_loader.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "render/headless_volume_renderer.h"
#include "test_volumes.h"

namespace voxscope::render {
namespace {

using core::Image;
using core::RenderSettings;
using core::TransferFunction;
using core::Volume;
using namespace voxscope::test;

struct PipelinePair {
    Image fragment, compute;
};

PipelinePair renderBoth(const Volume& volume, const TransferFunction& function,
                        const core::OrbitCamera& camera, RenderSettings settings, int width,
                        int height, const glm::mat4& worldFromLocal = glm::mat4(1.0f)) {
    HeadlessVolumeRenderer gpu(width, height);
    gpu.upload(volume, function);
    PipelinePair pair;
    settings.pipeline = core::Pipeline::Fragment;
    gpu.draw(camera, settings, worldFromLocal);
    pair.fragment = gpu.read();
    settings.pipeline = core::Pipeline::Compute;
    gpu.draw(camera, settings, worldFromLocal);
    pair.compute = gpu.read();
    return pair;
}

int visiblePixels(const Image& image) {
    int count = 0;
    for (const glm::vec4& pixel : image.pixels) {
        count += core::toByte(pixel.a) > 0 ? 1 : 0;
    }
    return count;
}

void expectSame(const PipelinePair& pair, const std::string& name) {
    // Not trivially equal: the volume must show.
    ASSERT_GT(visiblePixels(pair.fragment), 0) << name;
    const int difference = maxByteDifference(pair.fragment, pair.compute);
    EXPECT_EQ(difference, 0) << name << ": images in "
                             << writeComparison("compute-" + name, pair.compute, pair.fragment);
}

class ComputePipeline : public testing::Test {
protected:
    void SetUp() override {
        HeadlessVolumeRenderer probe(1, 1);
        if (!VolumeRenderer::computeAvailable()) {
            GTEST_SKIP() << "no compute shaders on " << probe.glRenderer();
        }
    }
};

TEST_F(ComputePipeline, MatchesTheFragmentPipelineOnThinPlanesInEveryMode) {
    const Volume volume = thinPlanesVolume({64, 40, 40});
    const TransferFunction function = thinPlanesFunction();
    RenderSettings frontToBack, backToFront, mip, jittered;
    backToFront.compositing = core::Compositing::BackToFront;
    mip.mode = core::RenderMode::MaximumIntensityProjection;
    jittered.jitter = true;
    int index = 0;
    for (RenderSettings settings : {frontToBack, backToFront, mip, jittered}) {
        for (const bool skipping : {false, true}) {
            settings.emptySpaceSkipping = skipping;
            core::OrbitCamera camera;
            camera.azimuthDeg = 37.0f;
            // 61 x 45: not a multiple of the 8 x 8 work groups, so the edge groups are tested.
            expectSame(renderBoth(volume, function, camera, settings, 61, 45),
                       "planes-" + std::to_string(index++));
        }
    }
}

TEST_F(ComputePipeline, MatchesTheFragmentPipelineInsideTheVolumeAndUnderATransform) {
    const Volume volume = core::makeSheppLogan(48, core::SheppLoganContrast::Modified);
    const TransferFunction ramp;
    expectSame(renderBoth(volume, ramp, insideCamera(), RenderSettings{}, 48, 48), "inside");
    const glm::mat4 turned = glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.6f, 1.2f)),
                                         0.7f, glm::vec3(0.3f, 1.0f, 0.2f));
    expectSame(renderBoth(volume, ramp, core::OrbitCamera{}, RenderSettings{}, 48, 48, turned),
               "transformed");
}

TEST_F(ComputePipeline, MatchesTheFragmentPipelineOnRealDataShaded) {
    const auto path = std::filesystem::path(VOXSCOPE_DATA_DIR) / "lobster.raw";
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "real data not found at " << path;
    }
    const Volume volume = core::loadRaw(path);
    const TransferFunction ramp;
    for (const auto mode :
         {core::RenderMode::DirectVolumeRendering, core::RenderMode::MaximumIntensityProjection}) {
        RenderSettings settings;
        settings.mode = mode;
        expectSame(
            renderBoth(volume, ramp, core::OrbitCamera{}, settings, 96, 96),
            mode == core::RenderMode::MaximumIntensityProjection ? "lobster-mip" : "lobster-dvr");
    }
}

}  // namespace
}  // namespace voxscope::render
