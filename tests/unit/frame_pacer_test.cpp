// The views' frame pacing, driven by a fake clock (the test's own milliseconds): coalesced
// requests, reduced scale while an interaction goes on, one full frame when it pauses, and
// progressive refinement of a still picture within its frame count and time budget.

#include "core/scene/frame_pacer.h"

#include <gtest/gtest.h>

namespace voxscope::core {
namespace {

using Frame = FramePacer::Frame;

// A pacer whose first frame (the new view's) was drawn whole in `fullMs`, with refinement off
// unless asked for.
FramePacer pacerAfterFirstFrame(double fullMs, unsigned refineFrames = 1) {
    FramePacer pacer;
    pacer.setRefineFrames(refineFrames);
    EXPECT_EQ(pacer.next(0.0, true), (Frame{1.0f, 0}));
    pacer.drawn(1.0f, fullMs);
    return pacer;
}

TEST(FramePacer, RequestsBeforeAFrameIsGivenCoalesceIntoOne) {
    FramePacer pacer = pacerAfterFirstFrame(10.0);
    EXPECT_EQ(pacer.next(1.0, true), std::nullopt);  // nothing asked for
    EXPECT_EQ(pacer.wakeAt(1.0, true), std::nullopt);
    pacer.request();
    pacer.request();
    pacer.request();
    EXPECT_EQ(pacer.wakeAt(2.0, true), 2.0);  // at once
    EXPECT_EQ(pacer.next(2.0, true), (Frame{1.0f, 0}));
    EXPECT_EQ(pacer.next(2.0, true), std::nullopt);
    EXPECT_FALSE(pacer.wanted());
}

TEST(FramePacer, SlowFramesDropToTheScaleThatMeetsTheSmoothTimeWhileMoving) {
    // Full frames of 120 ms against the default 30 ms: a quarter of the pixels, half a side.
    FramePacer pacer = pacerAfterFirstFrame(120.0);
    pacer.interact(10.0);
    pacer.request();
    EXPECT_TRUE(pacer.interacting());
    EXPECT_EQ(pacer.next(10.0, true), (Frame{0.5f, 0}));
    pacer.drawn(0.5f, 31.0);
    EXPECT_EQ(pacer.lastScale(), 0.5f);
    EXPECT_EQ(pacer.fullFrameMs(), 120.0);  // a reduced frame says nothing of a full one
    // 1920 ms a full frame would ask for an eighth of a side (sqrt(30 / 1920)): the floor.
    FramePacer slow = pacerAfterFirstFrame(1920.0);
    slow.interact(0.0);
    EXPECT_EQ(slow.scale(), FramePacer::kMinInteractiveScale);
    // Frames as fast as the smooth time stay whole while moving.
    FramePacer fast = pacerAfterFirstFrame(30.0);
    fast.interact(0.0);
    fast.request();
    EXPECT_EQ(fast.next(0.0, true), (Frame{1.0f, 0}));
}

TEST(FramePacer, AnInteractionThatPausesGetsOneFullFrame) {
    FramePacer pacer = pacerAfterFirstFrame(120.0);
    pacer.interact(100.0);
    pacer.request();
    ASSERT_EQ(pacer.next(100.0, true), (Frame{0.5f, 0}));
    pacer.interact(250.0);  // the drag goes on: the pause counts from here
    EXPECT_EQ(pacer.wakeAt(260.0, true), 250.0 + FramePacer::kSettleMs);
    EXPECT_EQ(pacer.next(449.0, true), std::nullopt);
    EXPECT_TRUE(pacer.interacting());
    EXPECT_EQ(pacer.next(450.0, true), (Frame{1.0f, 0}));
    EXPECT_FALSE(pacer.interacting());
    EXPECT_EQ(pacer.next(451.0, true), std::nullopt);
}

TEST(FramePacer, AStillPictureRefinesUpToItsFrameCount) {
    FramePacer pacer = pacerAfterFirstFrame(100.0, 4);
    // Not while there is no volume to sample.
    EXPECT_FALSE(pacer.refinementWanted(false));
    EXPECT_EQ(pacer.next(1.0, false), std::nullopt);
    // Three jittered frames on top of the first, each averaged into the ones before it.
    for (unsigned before = 1; before < 4; ++before) {
        EXPECT_EQ(pacer.wakeAt(2.0, true), 2.0);
        EXPECT_EQ(pacer.next(2.0, true), (Frame{1.0f, before}));
        EXPECT_EQ(pacer.next(2.0, true), std::nullopt);  // until that one is drawn
        EXPECT_TRUE(pacer.awaitingDraw());
        pacer.drawn(1.0f, 100.0);
        EXPECT_FALSE(pacer.awaitingDraw());
        EXPECT_EQ(pacer.framesAveraged(), before + 1);
    }
    EXPECT_EQ(pacer.next(3.0, true), std::nullopt);
    EXPECT_EQ(pacer.wakeAt(3.0, true), std::nullopt);
    // A change starts again from one frame; one that was not drawn after all (a hidden view)
    // holds nothing back.
    pacer.request();
    EXPECT_EQ(pacer.next(4.0, true), (Frame{1.0f, 0}));
    EXPECT_EQ(pacer.framesAveraged(), 1u);
    pacer.notDrawn();
    EXPECT_EQ(pacer.next(5.0, true), (Frame{1.0f, 1}));
}

TEST(FramePacer, RefinementStopsAtItsTimeBudget) {
    // 1500 ms frames against 4000 ms: with 1 or 2 frames averaged (1500, 3000 ms < 4000) one
    // more is drawn, with 3 (4500 ms) none.
    FramePacer pacer = pacerAfterFirstFrame(1500.0, 16);
    EXPECT_EQ(pacer.next(1.0, true), (Frame{1.0f, 1}));
    pacer.drawn(1.0f, 1500.0);
    EXPECT_EQ(pacer.next(2.0, true), (Frame{1.0f, 2}));
    pacer.drawn(1.0f, 1500.0);
    EXPECT_EQ(pacer.next(3.0, true), std::nullopt);
    EXPECT_EQ(pacer.framesAveraged(), 3u);
}

TEST(FramePacer, NoRefinementWhileMovingOrOnAReducedPicture) {
    FramePacer pacer = pacerAfterFirstFrame(120.0, 16);
    pacer.interact(0.0);
    EXPECT_FALSE(pacer.refinementWanted(true));
    pacer.request();
    ASSERT_EQ(pacer.next(0.0, true), (Frame{0.5f, 0}));
    EXPECT_EQ(pacer.framesAveraged(), 0u);  // a reduced frame is no start for averaging
    // A grab at full scale starts the still picture as a given frame does.
    pacer.began(1.0f);
    EXPECT_EQ(pacer.framesAveraged(), 1u);
}

}  // namespace
}  // namespace voxscope::core
