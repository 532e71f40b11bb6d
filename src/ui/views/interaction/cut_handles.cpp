#include "ui/views/interaction/cut_handles.h"

#include <QMouseEvent>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/scene/volume_cut.h"
#include "ui/document/scene_document.h"

namespace voxscope::ui {

std::optional<CutOverlay::Shape> CutHandles::shape(const ViewContext& context,
                                                   std::array<QPointF, 7>* axes) const {
    const SceneDocument& document = context.document;
    const core::NodeId node = document.volumeNode();
    const auto& volume = document.loadedVolume().volume;
    if (context.tool != Tool::Crop || node == core::kNoNode || !volume) {
        return std::nullopt;
    }
    const glm::mat4 worldFromLocal = document.scene().worldMatrix(node);
    const auto at = [&](glm::vec3 local) {
        return context.view.project(glm::vec3(worldFromLocal * glm::vec4(local, 1.0f)));
    };
    // Pixels per unit of a value along a local direction, measured over a tenth of a unit
    // (short enough that perspective keeps it straight).
    const auto axisAt = [&](glm::vec3 local, glm::vec3 perUnit) {
        return (at(local + 0.1f * perUnit) - at(local)) / 0.1;
    };
    constexpr double kMinAxisPixels = 20.0;  // a face seen edge on: no handle
    const core::RenderSettings& settings = document.renderSettings();
    const glm::vec3 extent = volume->normalizedExtent();
    const core::LocalBox box = core::croppedBox(extent, settings.crop);
    CutOverlay::Shape shape;
    for (int corner = 0; corner < 8; ++corner) {
        shape.corners[std::size_t(corner)] =
            at({corner & 1 ? box.high.x : box.low.x, corner & 2 ? box.high.y : box.low.y,
                corner & 4 ? box.high.z : box.low.z});
    }
    for (int face = 0; face < core::kCropFaces; ++face) {
        glm::vec3 perUnit(0.0f);
        perUnit[face / 2] = extent[face / 2];
        const glm::vec3 centre = core::cropFaceCentre(extent, settings.crop, face);
        const QPointF axis = axisAt(centre, perUnit);
        if (std::hypot(axis.x(), axis.y()) >= kMinAxisPixels) {
            shape.faces[std::size_t(face)] = at(centre);
        }
        if (axes) {
            (*axes)[std::size_t(face)] = axis;
        }
    }
    if (settings.clip.enabled) {
        const glm::vec3 anchor = core::clipPlaneAnchor(settings.clip);
        const glm::vec3 perUnit =
            settings.clip.normal / glm::dot(settings.clip.normal, settings.clip.normal);
        shape.clipAnchor = at(anchor);
        shape.clipNormalEnd = at(anchor + 0.15f * glm::normalize(settings.clip.normal));
        if (axes) {
            (*axes)[CutOverlay::kClipHandle] = axisAt(anchor, perUnit);
        }
    }
    shape.active = m_drag ? m_drag->handle : -1;
    return shape;
}

void CutHandles::updateOverlay(const ViewContext& context) const {
    context.view.cutOverlay().setShape(shape(context));
}

bool CutHandles::press(const ViewContext& context, const QMouseEvent& event) {
    if (event.button() != Qt::LeftButton || context.tool != Tool::Crop) {
        return false;
    }
    std::array<QPointF, 7> axes;
    CutOverlay& overlay = context.view.cutOverlay();
    overlay.setShape(shape(context, &axes));
    const int handle = overlay.handleAt(event.position());
    if (handle < 0) {
        return false;
    }
    const core::RenderSettings& settings = context.document.renderSettings();
    const float start =
        handle == CutOverlay::kClipHandle
            ? settings.clip.distance
            : (handle % 2 == 0 ? settings.crop.low : settings.crop.high)[handle / 2];
    m_drag = Drag{handle, start, event.position(), axes[std::size_t(handle)],
                  MergeKey::renderSettingDrag()};
    updateOverlay(context);
    return true;
}

void CutHandles::drag(const ViewContext& context, const QMouseEvent& event) {
    const QPointF travel = event.position() - m_drag->pressPosition;
    const QPointF axis = m_drag->axis;
    const double lengthSquared = QPointF::dotProduct(axis, axis);
    if (lengthSquared <= 0.0) {
        return;
    }
    const float value = m_drag->start + float(QPointF::dotProduct(travel, axis) / lengthSquared);
    core::RenderSettings settings = context.document.renderSettings();
    if (m_drag->handle == CutOverlay::kClipHandle) {
        settings.clip.distance = value;
    } else {
        settings.crop = core::movedCropFace(settings.crop, m_drag->handle, value);
    }
    context.document.setRenderSettings(settings, m_drag->mergeKey);
}

bool CutHandles::release(const ViewContext& context, const QMouseEvent&) {
    m_drag.reset();
    updateOverlay(context);
    return true;
}

}  // namespace voxscope::ui
