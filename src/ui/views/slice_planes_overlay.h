#pragma once

#include <QColor>
#include <QPointF>
#include <QWidget>
#include <array>
#include <functional>
#include <glm/vec3.hpp>
#include <vector>

#include "core/volume/volume_slice.h"

namespace voxscope::ui {

class SceneDocument;

/// Drawn over the perspective view while 2D views show slices, letting the mouse through: each
/// slice's outline where it cuts the volume, in the slice's colour (slice_colours.h), in the
/// view's logical pixels. Outlines, not depth-tested: a plane behind the data still shows.
class SlicePlanesOverlay final : public QWidget {
    Q_OBJECT
public:
    struct Outline {
        std::array<QPointF, 4> corners;  // in order round the plane
        QColor colour;
    };

    /// A slice's outline: its pixels' outer edges, half a pixel beyond the first and last
    /// centres, each corner put on the view by `viewAtLocal` (node-local point to logical
    /// pixels).
    static Outline outlineOf(const core::Volume& volume, const core::SlicePlane& plane,
                             const std::function<QPointF(glm::dvec3)>& viewAtLocal);

    explicit SlicePlanesOverlay(QWidget* parent);
    /// The outlines of the slices the document's 2D views show, each corner put on the view
    /// by `viewAtWorld` (world point to logical pixels).
    void showPlanes(const SceneDocument& document,
                    const std::function<QPointF(glm::vec3)>& viewAtWorld);
    void setOutlines(std::vector<Outline> outlines);
    const std::vector<Outline>& outlines() const { return m_outlines; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<Outline> m_outlines;
};

}  // namespace voxscope::ui
