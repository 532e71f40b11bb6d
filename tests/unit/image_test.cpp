#include "core/base/image.h"

#include <gtest/gtest.h>

#include "core/base/input_error.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

TEST(Image, ToByteRoundsToNearestAndClamps) {
    EXPECT_EQ(toByte(0.0f), 0);
    EXPECT_EQ(toByte(1.0f), 255);
    EXPECT_EQ(toByte(0.5f), 128);  // 127.5 rounds away from zero
    EXPECT_EQ(toByte(100.0f / 255.0f), 100);
    EXPECT_EQ(toByte(-1.0f), 0);
    EXPECT_EQ(toByte(7.0f), 255);
}

TEST(Image, PngRoundTripKeepsEveryByteAndTheTopRowFirst) {
    voxscope::test::ScratchDir dir;
    Image image(3, 2);
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 3; ++column) {
            image.at(column, row) = glm::vec4(column * 50, row * 200, 17, 255 - column) / 255.0f;
        }
    }
    writePng(dir.file("tiny.png"), image);
    const Image loaded = readPng(dir.file("tiny.png"));
    ASSERT_EQ(loaded.width, 3);
    ASSERT_EQ(loaded.height, 2);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(toByte(loaded.pixels[i][c]), toByte(image.pixels[i][c]));
        }
    }
    EXPECT_EQ(toByte(loaded.at(0, 1).g), 200);  // row 1 is the lower row
}

TEST(Image, ReadingSomethingElseNamesTheFile) {
    voxscope::test::ScratchDir dir;
    const auto path = dir.write("not.png", "this is text");
    try {
        readPng(path);
        ADD_FAILURE() << "read text as a PNG";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
    }
}

}  // namespace
}  // namespace voxscope::core
