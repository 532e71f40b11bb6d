#include "core/scene/still_frame.h"

#include "core/scene/patient_placement.h"
#include "core/volume/brick_grid.h"
#include "core/volume/gradient_volume.h"

namespace voxscope::core {

ViewVolume stillVolume(std::shared_ptr<const Volume> volume, const RenderSettings& settings) {
    ViewVolume still;
    if (settings.emptySpaceSkipping) {
        still.bricks = std::make_shared<const BrickGrid>(*volume);
    }
    if (readsPrecomputedGradients(settings) &&
        volume->voxelCount() <= GradientVolume::kMaxVoxelsByDefault) {
        still.gradients = std::make_shared<const GradientVolume>(*volume);
    }
    still.volume = std::move(volume);
    still.version = 1;  // one volume for the command's whole life
    return still;
}

Scene volumeAloneScene(const Volume& volume, NodeId& node) {
    Scene scene;
    node = scene.add(NodeKind::Volume, "volume", kNoNode, patientNodeTransform(volume));
    scene.node(node).boxExtent = volume.normalizedExtent();
    return scene;
}

StillView orbitView(const OrbitCamera& camera, int width, int height) {
    return {camera.viewMatrix(),
            camera.projectionMatrix(float(width) / float(height)),
            camera.projection == Projection::Orthographic,
            {width, height}};
}

ViewFrame stillFrame(Scene scene, NodeId volumeNode, ViewVolume volume,
                     const TransferFunction& transferFunction, ValueDomain domain,
                     const RenderSettings& settings, const StillView& view) {
    ViewFrame frame;
    frame.scene = std::move(scene);
    frame.volumeNode = volumeNode;
    frame.volume = std::move(volume);
    frame.transferFunction = transferFunction;
    frame.transferVersion = 1;
    frame.valueDomain = domain;
    frame.settings = settings;
    frame.view = view.view;
    frame.projection = view.projection;
    frame.orthographic = view.orthographic;
    frame.fullSize = view.size;
    frame.background = settings.background;
    return frame;
}

}  // namespace voxscope::core
