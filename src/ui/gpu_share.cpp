#include "ui/gpu_share.h"

#include "core/base/input_error.h"
#include "ui/scene_document.h"

namespace voxscope::ui {

std::shared_ptr<render::VolumeTextures> GpuShare::acquire() {
    std::shared_ptr<State> state = m_state.lock();
    if (!state) {
        state = std::make_shared<State>();
        m_state = state;
    }
    return {state, &state->textures};  // shares ownership of the whole state
}

QString GpuShare::update(const SceneDocument& document) {
    const std::shared_ptr<State> state = m_state.lock();
    if (!state) {
        return {};
    }
    const LoadedVolume& loaded = document.loadedVolume();
    if (state->volumeVersion != document.volumeVersion()) {
        state->volumeVersion = document.volumeVersion();
        try {
            // A closed volume (no data) leaves a one-voxel texture, so the GPU copy goes too.
            if (loaded.volume) {
                state->textures.setVolume(*loaded.volume);
            } else {
                state->textures.clearVolume();
            }
            state->error.clear();
        } catch (const core::InputError& e) {
            state->error = QString::fromStdString(e.what());
        }
    }
    if (loaded.volume && core::readsPrecomputedGradients(document.renderSettings())) {
        state->textures.prepareGradients(*loaded.volume, loaded.gradients.get());  // once
    }
    if (state->transferVersion != document.transferVersion()) {
        state->transferVersion = document.transferVersion();
        state->textures.setTransferFunction(document.transferFunction());
    }
    return state->error;
}

}  // namespace voxscope::ui
