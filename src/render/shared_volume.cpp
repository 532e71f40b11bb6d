#include "render/shared_volume.h"

#include "core/base/input_error.h"
#include "core/scene/view_frame.h"
#include "render/volume_textures.h"

namespace voxscope::render {

SharedVolume::SharedVolume() : m_textures(std::make_unique<VolumeTextures>()) {}

SharedVolume::~SharedVolume() = default;

std::string SharedVolume::update(const core::ViewFrame& frame) {
    const core::ViewVolume& volume = frame.volume;
    if (m_volumeVersion != volume.version) {
        m_volumeVersion = volume.version;
        try {
            // A closed volume (no data) leaves a one-voxel texture, so the GPU copy goes too.
            if (volume.volume) {
                m_textures->setVolume(*volume.volume);
            } else {
                m_textures->clearVolume();
            }
            m_error.clear();
        } catch (const core::InputError& e) {
            m_error = e.what();
        }
    }
    if (volume.volume && core::readsPrecomputedGradients(frame.settings)) {
        m_textures->prepareGradients(*volume.volume, volume.gradients.get());  // once
    }
    if (m_transferVersion != frame.transferVersion) {
        m_transferVersion = frame.transferVersion;
        m_textures->setTransferFunction(frame.transferFunction);
    }
    // The function's range (contracts section 5), set only when it changed: a plain edit of the
    // function costs its one 1D-texture upload and nothing more.
    if (volume.volume) {
        const core::ValueDomain wanted =
            frame.valueDomain.value_or(core::defaultValueDomain(*volume.volume));
        if (!(m_textures->domain() == wanted)) {
            m_textures->setValueDomain(wanted);
        }
    }
    return m_error;
}

std::shared_ptr<SharedVolume> SharedVolumeSlot::acquire() {
    std::shared_ptr<SharedVolume> volume = m_volume.lock();
    if (!volume) {
        volume = std::make_shared<SharedVolume>();
        m_volume = volume;
    }
    return volume;
}

}  // namespace voxscope::render
