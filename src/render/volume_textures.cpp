#include "render/volume_textures.h"

#include <algorithm>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/transfer/brick_occupancy.h"
#include "core/volume/gradient_volume.h"

namespace voxscope::render {

namespace {

// An empty 1x1x1 volume, so that textures without a volume still draw well-defined nothing.
core::Volume placeholderVolume() {
    core::Volume volume({1, 1, 1}, glm::vec3(1.0f), core::VoxelType::UInt8);
    volume.voxels8()[0] = 0;
    volume.updateValueRange();
    return volume;
}

// Slices of gradient texels made and uploaded at once (16 MiB for 512 x 512 slices).
constexpr int kGradientSlabSlices = 16;

// A brick-sized 3D texture read with texelFetch: nearest, no mipmaps.
Texture makeBrickTexture(GLint internalFormat, GLenum format, GLenum type, glm::ivec3 size,
                         const void* data) {
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_3D, texture.id());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, internalFormat, size.x, size.y, size.z, 0, format, type, data);
    return texture;
}

// A voxel-sized 3D texture sampled with trilinear filtering, clamped to the edge like the CPU
// reference's sampling; rows packed tight.
Texture makeVoxelTexture(GLint internalFormat, GLenum format, GLenum type, glm::ivec3 dims,
                         const void* data) {
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_3D, texture.id());
    for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
        glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    }
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd byte counts are packed tight
    glTexImage3D(GL_TEXTURE_3D, 0, internalFormat, dims.x, dims.y, dims.z, 0, format, type, data);
    return texture;
}

}  // namespace

VolumeTextures::VolumeTextures() : m_transfer(createTexture()), m_geometry(placeholderVolume()) {
    glBindTexture(GL_TEXTURE_1D, m_transfer.id());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, core::kTransferEntryCount, 0, GL_RGBA, GL_FLOAT,
                 core::TransferFunction().data());
    clearVolume();
}

void VolumeTextures::clearVolume() { setVolume(placeholderVolume()); }

void VolumeTextures::setVolume(const core::Volume& volume) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    const glm::ivec3 dims = volume.dims();
    if (dims.x > maxSize || dims.y > maxSize || dims.z > maxSize) {
        throw core::InputError("volume: expected at most " + std::to_string(maxSize) +
                               " voxels a side (GL_MAX_3D_TEXTURE_SIZE), found " +
                               std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                               std::to_string(dims.z));
    }
    const bool eightBit = volume.type() == core::VoxelType::UInt8;
    m_volume = makeVoxelTexture(eightBit ? GL_R8 : GL_R16, GL_RED,
                                eightBit ? GL_UNSIGNED_BYTE : GL_UNSIGNED_SHORT, dims,
                                volume.bytes().data());
    m_geometry = core::VolumeGeometry(volume);
    m_valueScale = eightBit ? 255.0f : 65535.0f;
    m_domain = core::defaultValueDomain(volume);
    m_valueRange = volume.valueRange();
    m_units = volume.units();

    m_bricks.emplace(volume);
    std::vector<glm::vec2> ranges;
    for (const core::ValueRange& range : m_bricks->ranges()) {
        ranges.emplace_back(float(range.min), float(range.max));
    }
    m_brickRange =
        makeBrickTexture(GL_RG32F, GL_RG, GL_FLOAT, m_bricks->brickCount(), ranges.data());
    uploadOccupancy();
    m_gradients = Texture();
    m_gradientsPrepared = false;
}

void VolumeTextures::prepareGradients(const core::Volume& volume,
                                      const core::GradientVolume* precomputed) {
    if (m_gradientsPrepared) {
        return;
    }
    m_gradientsPrepared = true;
    if (volume.voxelCount() > core::GradientVolume::kMaxVoxels) {
        return;
    }
    if (precomputed) {
        m_gradients = makeVoxelTexture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, precomputed->dims(),
                                       precomputed->texels().data());
        m_gradientValueRange = precomputed->valueRange();
        return;
    }
    // Made and uploaded a slab of slices at a time: the host holds kGradientSlabSlices slices of
    // texels, never a second volume of 4 bytes a voxel.
    const glm::ivec3 dims = volume.dims();
    m_gradients = makeVoxelTexture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, dims, nullptr);
    std::vector<glm::u8vec4> texels(std::size_t(dims.x) * dims.y * kGradientSlabSlices);
    for (int z = 0; z < dims.z; z += kGradientSlabSlices) {
        const int slices = std::min(kGradientSlabSlices, dims.z - z);
        core::GradientVolume::encodeGradientSlab(volume, z, z + slices, texels.data());
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, dims.x, dims.y, slices, GL_RGBA,
                        GL_UNSIGNED_BYTE, texels.data());
    }
    m_gradientValueRange = core::GradientVolume::valueRangeFor(volume);
}

void VolumeTextures::setValueDomain(core::ValueDomain domain) {
    m_domain = domain;
    uploadOccupancy();
}

void VolumeTextures::uploadOccupancy() {
    const std::vector<std::uint8_t> occupied = brickOccupancy(*m_bricks, m_function, m_domain);
    const std::size_t empty = std::size_t(std::count(occupied.begin(), occupied.end(), 0));
    m_emptyFraction = float(empty) / float(occupied.size());
    const std::vector<std::uint8_t> distances = m_bricks->emptyDistance(occupied);
    m_occupancy = makeBrickTexture(GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                                   m_bricks->brickCount(), distances.data());
}

void VolumeTextures::setTransferFunction(const core::TransferFunction& transferFunction) {
    glBindTexture(GL_TEXTURE_1D, m_transfer.id());
    glTexSubImage1D(GL_TEXTURE_1D, 0, 0, core::kTransferEntryCount, GL_RGBA, GL_FLOAT,
                    transferFunction.data());
    m_function = transferFunction;
    uploadOccupancy();
}

}  // namespace voxscope::render
