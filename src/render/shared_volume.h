#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace voxscope::core {
struct ViewFrame;
}

namespace voxscope::render {

class VolumeTextures;

/// The GPU copy of the views' volume and transfer function, shared by views whose contexts form
/// one share group (Qt::AA_ShareOpenGLContexts): the volume is uploaded once for all of them.
/// Made and destroyed with a context of that group current.
class SharedVolume {
public:
    SharedVolume();
    ~SharedVolume();
    SharedVolume(const SharedVolume&) = delete;
    SharedVolume& operator=(const SharedVolume&) = delete;

    /// Uploads what changed since the last call, judged by the frame's versions; with no volume
    /// in the frame the GPU copy of the last one is let go of. Needs a context of the group
    /// current. Returns why the volume cannot be drawn (empty when it can).
    std::string update(const core::ViewFrame& frame);
    VolumeTextures& textures() { return *m_textures; }

private:
    std::unique_ptr<VolumeTextures> m_textures;
    std::uint64_t m_volumeVersion = 0;
    std::uint64_t m_transferVersion = 0;
    std::string m_error;
};

/// Hands the views of one share group their SharedVolume: the first that asks creates it (its
/// context current), the last one to let go deletes it (its own context current).
class SharedVolumeSlot {
public:
    std::shared_ptr<SharedVolume> acquire();

private:
    std::weak_ptr<SharedVolume> m_volume;
};

}  // namespace voxscope::render
