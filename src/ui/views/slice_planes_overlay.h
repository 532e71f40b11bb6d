#pragma once

#include <QColor>
#include <QPointF>
#include <QWidget>
#include <array>
#include <vector>

namespace voxscope::ui {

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

    explicit SlicePlanesOverlay(QWidget* parent);
    void setOutlines(std::vector<Outline> outlines);
    const std::vector<Outline>& outlines() const { return m_outlines; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<Outline> m_outlines;
};

}  // namespace voxscope::ui
