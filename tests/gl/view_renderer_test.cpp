// A view's frames drawn with OpenGL (render::ViewRenderer) against the same frames drawn on the
// CPU (core::drawViewOnCpu), here for progressive refinement: a still view's jittered frames
// averaged in the GPU's float texture give the picture that averaging the CPU's frames gives.
#include "render/view_renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

#include "core/cpu/cpu_view_layers.h"
#include "core/volume/phantom.h"
#include "image_compare.h"
#include "render/headless_context.h"
#include "render/offscreen_target.h"
#include "render/shared_volume.h"

namespace voxscope::render {
namespace {

constexpr int kSize = 96;

core::ViewFrame phantomFrame() {
    core::ViewFrame frame;
    frame.volumeNode = frame.scene.add(core::NodeKind::Volume, "volume");
    frame.volume.volume = std::make_shared<const core::Volume>(
        core::makeSheppLogan(64, core::SheppLoganContrast::Modified));
    frame.volume.version = 1;
    frame.view = glm::lookAt(glm::vec3(0.3f, 0.2f, 1.6f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    frame.projection = glm::perspective(glm::radians(30.0f), 1.0f, 0.1f, 10.0f);
    frame.fullSize = {kSize, kSize};
    frame.background = {0.17f, 0.18f, 0.20f};
    frame.settings.stepVoxels = 1.0f;  // coarse, so that the frames differ
    frame.settings.gradients = core::Gradients::OnTheFly;
    return frame;
}

// Frame k of a still view, as ViewportWidget::refine makes it.
core::ViewFrame refinementFrame(unsigned framesBefore) {
    core::ViewFrame frame = phantomFrame();
    frame.framesBefore = framesBefore;
    frame.settings.jitter = framesBefore > 0;
    frame.settings.jitterFrame = framesBefore;
    return frame;
}

// A view renderer drawing into an offscreen target of kSize^2, in its own context.
struct ViewOnTarget {
    ViewOnTarget() {
        target.bind();
        GLint bound = 0;
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
        framebuffer = GLuint(bound);
    }
    std::string draw(const core::ViewFrame& frame, bool nextBand = false) {
        return renderer.draw(frame, framebuffer, {kSize, kSize}, nextBand);
    }
    core::Image picture() const { return target.readColour(); }

    const HeadlessContext context;
    const OffscreenTarget target{kSize, kSize};
    GLuint framebuffer = 0;
    ViewRenderer renderer{std::make_shared<SharedVolume>()};
};

TEST(ViewRenderer, AveragesAStillViewsFramesAsTheCpuDoes) {
    ViewOnTarget view;

    constexpr unsigned kFrames = 8;
    core::Image cpuAverage, gpuFirst;
    for (unsigned k = 0; k < kFrames; ++k) {
        const core::ViewFrame frame = refinementFrame(k);
        EXPECT_EQ(view.draw(frame), "");
        if (k == 0) {
            gpuFirst = view.picture();
        }
        core::addToMean(cpuAverage, core::drawViewOnCpu(frame), int(k));
    }
    const core::Image gpuAverage = view.picture();
    // The averages agree as single frames do (the GL tests' 40 dB), and averaging moved the
    // picture: eight frames at a one-voxel step are not the first one.
    std::printf("GPU average against the CPU's %.1f dB, against its own first frame %.1f dB\n",
                test::psnr(gpuAverage, cpuAverage), test::psnr(gpuAverage, gpuFirst));
    EXPECT_GT(test::psnr(gpuAverage, cpuAverage), 40.0);
    EXPECT_LT(test::psnr(gpuAverage, gpuFirst), 60.0);

    // A frame with framesBefore 0 starts again: the picture is that frame alone.
    view.draw(refinementFrame(0));
    EXPECT_EQ(test::maxByteDifference(view.picture(), gpuFirst), 0);
}

// Item 10 of the first-minutes issue: a slow full frame is drawn in bands of rows, one a call,
// so that the window answers between them. Whole, it is exactly the frame drawn at once; half
// drawn, the target shows the new rows at the top over the last picture shown.
TEST(ViewRenderer, AFrameDrawnInBandsIsTheFrameDrawnAtOnce) {
    ViewOnTarget view;

    core::ViewFrame empty = phantomFrame();
    empty.scene.remove(empty.volumeNode);  // the background alone, shown first
    view.draw(empty);
    const core::Image background = view.picture();

    core::ViewFrame whole = phantomFrame();
    view.draw(whole);
    EXPECT_FALSE(view.renderer.bandsPending());
    const core::Image atOnce = view.picture();
    view.draw(empty);

    core::ViewFrame banded = phantomFrame();
    banded.bandMs = 1e-6;  // the smallest bands: a few rows each
    view.draw(banded);
    ASSERT_TRUE(view.renderer.bandsPending());
    const core::Image firstBand = view.picture();
    int calls = 1;
    while (view.renderer.bandsPending() && calls < 1000) {
        view.draw(banded, true);
        ++calls;
    }
    EXPECT_FALSE(view.renderer.bandsPending());
    EXPECT_GE(calls, kSize / 16);  // 16 rows at first, then a few a band
    EXPECT_EQ(test::maxByteDifference(view.picture(), atOnce), 0);

    // After the first band: its 16 rows at the top as drawn whole, the bottom still the
    // background (the phantom covers the middle rows, so the two differ there).
    int topDifferent = 0, bottomDifferent = 0;
    for (int column = 0; column < kSize; ++column) {
        for (int row = 0; row < 16; ++row) {
            topDifferent += firstBand.at(column, row) != atOnce.at(column, row);
        }
        for (int row = 16; row < kSize; ++row) {
            bottomDifferent += firstBand.at(column, row) != background.at(column, row);
        }
    }
    EXPECT_EQ(topDifferent, 0);
    EXPECT_EQ(bottomDifferent, 0);
    EXPECT_GT(test::maxByteDifference(atOnce, background), 50);
}

}  // namespace
}  // namespace voxscope::render
