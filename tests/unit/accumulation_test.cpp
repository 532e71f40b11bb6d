// Progressive refinement: jittered frames averaged into a converged still picture (the app's
// still views and `voxscope render --accumulate N`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cli/render_command.h"
#include "core/base/image.h"
#include "core/cpu/cpu_ray_marcher.h"
#include "core/volume/phantom.h"
#include "image_compare.h"

namespace voxscope {
namespace {

constexpr double kGoldenFraction = 0.6180339887498949;

TEST(JitterFrames, FrameZeroIsTheSinglePicturesFraction) {
    for (unsigned pixel = 0; pixel < 50; ++pixel) {
        EXPECT_EQ(core::jitterFraction(pixel, 2 * pixel, 0),
                  core::jitterFraction(pixel, 2 * pixel));
    }
}

// Frame k moves the fraction on by k times the golden ratio's fraction, mod 1 (to 24 bits).
TEST(JitterFrames, EachFrameMovesTheFractionOnByTheGoldenRatio) {
    for (unsigned pixel = 0; pixel < 20; ++pixel) {
        const double first = core::jitterFraction(pixel, 7);
        for (unsigned frame = 1; frame < 40; ++frame) {
            const double expected = std::fmod(first + frame * kGoldenFraction, 1.0);
            double difference = std::abs(core::jitterFraction(pixel, 7, frame) - expected);
            difference = std::min(difference, 1.0 - difference);  // around the circle
            EXPECT_LT(difference, 1e-5) << "pixel " << pixel << " frame " << frame;
        }
    }
}

// Sixteen consecutive frames leave no gap on [0, 1) much wider than a sixteenth: every part of
// a step is sampled (the three-distance theorem gives at most about 1.6 / 16 here).
TEST(JitterFrames, SixteenFramesSpreadAPixelsSamplesOverTheStep) {
    for (unsigned pixel = 0; pixel < 100; ++pixel) {
        std::vector<float> fractions;
        for (unsigned frame = 0; frame < 16; ++frame) {
            fractions.push_back(core::jitterFraction(pixel, 3 * pixel + 1, frame));
        }
        std::sort(fractions.begin(), fractions.end());
        float widest = 1.0f - fractions.back() + fractions.front();
        for (std::size_t i = 1; i < fractions.size(); ++i) {
            widest = std::max(widest, fractions[i] - fractions[i - 1]);
        }
        EXPECT_LT(widest, 2.0f / 16.0f) << "pixel " << pixel;
    }
}

TEST(AddToMean, GivesTheAverageOfEveryFrameSoFar) {
    core::Image mean;
    const float values[] = {0.0f, 0.5f, 1.0f, 0.3f};
    for (int frame = 0; frame < 4; ++frame) {
        core::addToMean(mean, core::Image(3, 2, glm::vec4(values[frame])), frame);
    }
    ASSERT_EQ(mean.width, 3);
    ASSERT_EQ(mean.height, 2);
    for (const glm::vec4& pixel : mean.pixels) {
        EXPECT_NEAR(pixel.r, 0.45f, 1e-6f);  // (0 + 0.5 + 1 + 0.3) / 4
        EXPECT_NEAR(pixel.a, 0.45f, 1e-6f);
    }
    core::addToMean(mean, core::Image(1, 1, glm::vec4(0.7f)), 0);  // a fresh start
    EXPECT_EQ(mean.width, 1);
    EXPECT_EQ(mean.at(0, 0), glm::vec4(0.7f));
}

cli::RenderJob phantomJob(cli::Renderer renderer, float step, int accumulate) {
    cli::RenderJob job;
    job.renderer = renderer;
    job.width = 128;
    job.height = 128;
    job.camera.azimuthDeg = 0.0f;  // close up, face on: the skull's rings fill the picture
    job.camera.elevationDeg = 0.0f;
    job.camera.distance = 1.2f;
    job.settings.stepVoxels = step;
    job.accumulate = accumulate;
    return job;
}

// The measure: at step 0.5, 16 accumulated frames come clearly closer (several dB of
// PSNR) to a plain render at step 1/16 than one plain frame does, and the same holds for the
// reference. The volume and the shading are the application's defaults, where the rings were
// seen.
TEST(Accumulation, SixteenFramesAtAHalfStepComeCloseToASixteenthStep) {
    const core::Volume volume = core::makeSheppLogan(128, core::SheppLoganContrast::Modified);
    const core::TransferFunction ramp;
    for (const cli::Renderer renderer : {cli::Renderer::Cpu, cli::Renderer::Reference}) {
        const core::Image fine = cli::renderImage(phantomJob(renderer, 0.0625f, 1), volume, ramp);
        const core::Image plain = cli::renderImage(phantomJob(renderer, 0.5f, 1), volume, ramp);
        const core::Image averaged = cli::renderImage(phantomJob(renderer, 0.5f, 16), volume, ramp);
        const double plainDb = test::psnr(plain, fine);
        const double averagedDb = test::psnr(averaged, fine);
        std::printf("%s: plain step 0.5 %.1f dB, 16 frames %.1f dB against step 1/16\n",
                    cli::rendererName(renderer), plainDb, averagedDb);
        EXPECT_GT(averagedDb, plainDb + 6.0) << cli::rendererName(renderer);
    }
}

}  // namespace
}  // namespace voxscope
