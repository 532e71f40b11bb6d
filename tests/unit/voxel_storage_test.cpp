// The map from a file's voxel type to 8- or 16-bit storage and data units.
#include "core/io/medical/voxel_storage.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace voxscope::core::medical {
namespace {

template <class T>
StoredVoxels store(const std::vector<T>& values, FileVoxelType type, DataUnits fileUnits = {}) {
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(values.data()),
                                           values.size() * sizeof(T));
    return storeVoxels(bytes, type, glm::ivec3(int(values.size()), 1, 1), glm::vec3(1.0f),
                       fileUnits);
}

TEST(VoxelStorage, UnsignedEightBitsStayAsTheyAre) {
    const StoredVoxels s = store<std::uint8_t>({3, 200, 17}, FileVoxelType::UInt8);
    EXPECT_EQ(s.volume.type(), VoxelType::UInt8);
    EXPECT_EQ(s.volume.at(1, 0, 0), 200);
    EXPECT_EQ(s.volume.units(), DataUnits{});
    EXPECT_TRUE(s.precision.empty());
}

TEST(VoxelStorage, SignedSixteenBitsAreShiftedByTheirMinimum) {
    // CT: -1024 (air) to 3071, stored 0..4095 with offset -1024.
    const StoredVoxels s = store<std::int16_t>({-1024, 0, 3071}, FileVoxelType::Int16);
    EXPECT_EQ(s.volume.type(), VoxelType::UInt16);
    EXPECT_EQ(s.volume.at(0, 0, 0), 0);
    EXPECT_EQ(s.volume.at(1, 0, 0), 1024);
    EXPECT_EQ(s.volume.at(2, 0, 0), 4095);
    EXPECT_EQ(s.volume.units(), (DataUnits{-1024.0, 1.0}));
    EXPECT_TRUE(s.precision.empty());
}

TEST(VoxelStorage, TheFilesRescaleComposesWithTheShift) {
    // DICOM: stored -10..10, slope 2, intercept 100 -> values 80..120.
    const StoredVoxels s =
        store<std::int16_t>({-10, 0, 10}, FileVoxelType::Int16, DataUnits{100.0, 2.0});
    EXPECT_EQ(s.volume.units().value(s.volume.at(0, 0, 0)), 80.0);
    EXPECT_EQ(s.volume.units().value(s.volume.at(2, 0, 0)), 120.0);
}

TEST(VoxelStorage, NarrowThirtyTwoBitIntegersAreExact) {
    const StoredVoxels s = store<std::int32_t>({100000, 100005, 165535}, FileVoxelType::Int32);
    EXPECT_EQ(s.volume.units().value(s.volume.at(1, 0, 0)), 100005.0);
    EXPECT_EQ(s.volume.units().value(s.volume.at(2, 0, 0)), 165535.0);
    EXPECT_TRUE(s.precision.empty());
}

TEST(VoxelStorage, WideOrFractionalValuesAreRoundedAndSaySo) {
    // 0 .. 131070: twice 16 bits, so a step of 2.
    const StoredVoxels wide = store<std::int32_t>({0, 131070, 3}, FileVoxelType::Int32);
    EXPECT_DOUBLE_EQ(wide.volume.units().scale, 2.0);
    EXPECT_EQ(wide.volume.at(2, 0, 0), 2);  // 3 / 2 = 1.5 rounds to 2: value 4
    EXPECT_EQ(wide.precision, "rounded to 65536 levels: steps of 2.000000 in data units");
    const StoredVoxels floats = store<float>({0.0f, 0.5f, 1.0f}, FileVoxelType::Float32);
    EXPECT_EQ(floats.volume.at(1, 0, 0), 32768);  // 0.5 * 65535 = 32767.5, rounded up
    EXPECT_FALSE(floats.precision.empty());
}

TEST(VoxelStorage, IntegralFloatsAreExact) {
    const StoredVoxels s = store<float>({-5.0f, 7.0f}, FileVoxelType::Float32);
    EXPECT_EQ(s.volume.units().value(s.volume.at(1, 0, 0)), 7.0);
    EXPECT_TRUE(s.precision.empty());
}

// storeInPlace on a volume holding the file's values bit for bit gives what storeVoxels gives.
template <class T>
void expectInPlaceAsStoreVoxels(const std::vector<T>& values, FileVoxelType type,
                                DataUnits fileUnits) {
    const StoredVoxels copied = store<T>(values, type, fileUnits);
    ASSERT_TRUE(storesInPlace(type));
    Volume volume(glm::ivec3(int(values.size()), 1, 1), glm::vec3(1.0f), inPlaceStorage(type));
    ASSERT_EQ(volume.bytes().size(), values.size() * sizeof(T));
    std::memcpy(volume.bytes().data(), values.data(), volume.bytes().size());
    const StoredVoxels inPlace = storeInPlace(std::move(volume), type, fileUnits);
    EXPECT_EQ(inPlace.volume.type(), copied.volume.type());
    EXPECT_EQ(inPlace.volume.units(), copied.volume.units());
    EXPECT_EQ(inPlace.volume.valueRange().min, copied.volume.valueRange().min);
    EXPECT_EQ(inPlace.volume.valueRange().max, copied.volume.valueRange().max);
    EXPECT_EQ(inPlace.precision, copied.precision);
    for (int x = 0; x < int(values.size()); ++x) {
        EXPECT_EQ(inPlace.volume.at(x, 0, 0), copied.volume.at(x, 0, 0)) << x;
    }
}

TEST(VoxelStorage, InPlaceStorageOfEightAndSixteenBitsIsStoreVoxels) {
    const DataUnits rescale{-1024.0, 0.5};
    expectInPlaceAsStoreVoxels<std::uint8_t>({3, 0, 255, 17}, FileVoxelType::UInt8, rescale);
    expectInPlaceAsStoreVoxels<std::int8_t>({-128, 127, 0, -1}, FileVoxelType::Int8, rescale);
    expectInPlaceAsStoreVoxels<std::int8_t>({5, 9, 7}, FileVoxelType::Int8, {});
    expectInPlaceAsStoreVoxels<std::uint16_t>({0, 65535, 1, 32768}, FileVoxelType::UInt16, rescale);
    expectInPlaceAsStoreVoxels<std::int16_t>({-32768, 32767, -1, 0}, FileVoxelType::Int16, {});
    expectInPlaceAsStoreVoxels<std::int16_t>({-1024, 3071, 0}, FileVoxelType::Int16, rescale);
    expectInPlaceAsStoreVoxels<std::int16_t>({300, 300}, FileVoxelType::Int16, {});
    EXPECT_FALSE(storesInPlace(FileVoxelType::Int32));
    EXPECT_FALSE(storesInPlace(FileVoxelType::Float32));
}

TEST(VoxelStorage, EightBitSignedIsShiftedByItsMinimum) {
    const StoredVoxels s = store<std::int8_t>({-128, 127, -1}, FileVoxelType::Int8);
    EXPECT_EQ(s.volume.type(), VoxelType::UInt8);
    EXPECT_EQ(s.volume.at(0, 0, 0), 0);
    EXPECT_EQ(s.volume.at(1, 0, 0), 255);
    EXPECT_EQ(s.volume.at(2, 0, 0), 127);
    EXPECT_EQ(s.volume.units(), (DataUnits{-128.0, 1.0}));
}

TEST(VoxelStorage, ThirtyTwoBitShiftsAreExactAtTheirLimits) {
    const StoredVoxels u = store<std::uint32_t>({4294967295u, 4294901760u}, FileVoxelType::UInt32);
    EXPECT_EQ(u.volume.at(0, 0, 0), 65535);
    EXPECT_EQ(u.volume.at(1, 0, 0), 0);
    EXPECT_EQ(u.volume.units(), (DataUnits{4294901760.0, 1.0}));
    const StoredVoxels i =
        store<std::int32_t>({-2147483647 - 1, -2147418113}, FileVoxelType::Int32);
    EXPECT_EQ(i.volume.at(1, 0, 0), 65535);
    EXPECT_TRUE(i.precision.empty());
}

}  // namespace
}  // namespace voxscope::core::medical
