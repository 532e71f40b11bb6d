#pragma once

#include <QObject>
#include <cstddef>
#include <glm/vec2.hpp>
#include <optional>
#include <utility>

#include "core/scene/slice_frame.h"

class QComboBox;
class QWidget;

namespace voxscope::ui {

class SceneDocument;
class SliceCanvas;

/// A 2D view's slice: its surface (SliceCanvas, filling the view) and the selector in the
/// view's corner, with the ruler measured on it. Whenever the document's slice state changes it
/// gives the surface the core::SliceFrame of its view; it keeps the view's slice through the
/// crosshair.
class SliceView final : public QObject {
    Q_OBJECT
public:
    /// `view`: which 2D view (0 top, 1 front, 2 side); the surface and the selector are made
    /// children of `viewport`, over what it holds so far.
    SliceView(SceneDocument& document, std::size_t view, QWidget* viewport);

    SliceCanvas* canvas() const { return m_canvas; }
    QComboBox* selector() const { return m_selector; }
    /// Slice pixel positions; none: no ruler.
    void setRuler(std::optional<std::pair<glm::dvec2, glm::dvec2>> ruler);

signals:
    /// A person chose a plane (not the scene) in the selector.
    void planeChosen();

private:
    core::SliceFrame frame() const;
    void show();
    void followCrosshair();

    SceneDocument& m_document;
    std::size_t m_view;
    SliceCanvas* m_canvas;
    QComboBox* m_selector;
    std::optional<std::pair<glm::dvec2, glm::dvec2>> m_ruler;
};

}  // namespace voxscope::ui
