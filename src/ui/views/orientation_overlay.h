#pragma once

#include <QString>
#include <QWidget>
#include <array>
#include <glm/mat3x3.hpp>

#include "core/scene/view_camera.h"

class QPainter;

namespace voxscope::ui {

/// Patient direction letters at the middle of a view's edges (0 left, 1 right, 2 top,
/// 3 bottom), bold in the views' letter colour; the bottom one `bottomMargin` pixels up. The
/// orthographic views and the slice views both label their edges with it.
void drawEdgeLetters(QPainter& painter, QSize size, const std::array<QString, 4>& letters,
                     int bottomMargin);

/// Drawn over a view, letting the mouse through: in the perspective view an orientation marker
/// (the world axes from the camera, bottom left), in the orthographic views the patient
/// direction at the middle of each edge (contracts section 5). The marker's axes are labelled
/// L, S, A for a volume with patient geometry and X, Y, Z otherwise; the edge letters show only
/// with patient geometry (a raw file has no patient to point to).
class OrientationOverlay final : public QWidget {
    Q_OBJECT
public:
    explicit OrientationOverlay(QWidget* parent);

    void setView(const core::ViewCamera& camera, bool patient);
    /// The letter shown at an edge ("" when none): 0 left, 1 right, 2 top, 3 bottom.
    QString edgeLetters(int edge) const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void paintMarker(class QPainter& painter) const;
    void paintEdgeLetters(QPainter& painter) const;

    glm::mat3 m_viewFromWorld{1.0f};  // the camera's rotation
    bool m_perspective = true;
    bool m_patient = false;
};

}  // namespace voxscope::ui
