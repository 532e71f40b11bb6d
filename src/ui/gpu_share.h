#pragma once

#include <QString>
#include <memory>

#include "render/volume_textures.h"

namespace voxscope::ui {

class SceneDocument;

/// The GPU copy of the document's volume and transfer function, shared by the viewports, whose
/// contexts form one share group (Qt::AA_ShareOpenGLContexts): the volume is uploaded once.
/// The first viewport that needs it creates it; the last one to let go deletes it while its own
/// context is current.
class GpuShare {
public:
    /// Needs a context of the group current.
    std::shared_ptr<render::VolumeTextures> acquire();
    /// Uploads what changed in the document since the last call; needs a context current.
    /// Returns an error message when the volume cannot be uploaded (empty when all is well).
    QString update(const SceneDocument& document);

private:
    struct State {
        render::VolumeTextures textures;
        quint64 volumeVersion = 0;
        quint64 transferVersion = 0;
        QString error;
    };
    std::weak_ptr<State> m_state;
};

}  // namespace voxscope::ui
