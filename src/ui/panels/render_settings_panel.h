#pragma once

#include <QWidget>
#include <array>

#include "ui/document/merge_key.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace voxscope::ui {

class IsoValueSlider;
class SceneDocument;

/// How the volume is drawn: maximum intensity projection, the compositing direction, Phong
/// lighting and its coefficients, the gradient step h and the sample step (both in voxels),
/// and jitter. Every change shows in all views at once.
class RenderSettingsPanel : public QWidget {
    Q_OBJECT

public:
    explicit RenderSettingsPanel(SceneDocument& document, QWidget* parent = nullptr);

    QCheckBox* mipBox() const { return m_mip; }
    QComboBox* modeBox() const { return m_mode; }
    QDoubleSpinBox* cropBox(int index) const { return m_crop[std::size_t(index)]; }
    QCheckBox* clipBox() const { return m_clip; }
    QDoubleSpinBox* clipDistanceBox() const { return m_clipDistance; }
    IsoValueSlider* isoSlider() const { return m_isoSlider; }
    QDoubleSpinBox* isoBox() const { return m_isoBox; }
    /// Keeps the other side of the clip plane (one undo step).
    void flipClip();

private:
    void refresh();
    /// The volume's histogram and range behind the iso value's slider and box.
    void refreshVolume();
    /// Sets the iso value (data units), merging with the edit before it under mergeKey.
    void applyIso(double value, MergeKey mergeKey);
    /// mergeKey: a spin box's, whose successive steps are one undo step; none for the others.
    void apply(MergeKey mergeKey);

    SceneDocument& m_document;
    QCheckBox* m_mip;
    QComboBox* m_mode;  // RenderMode, by index
    QComboBox* m_compositing;
    QCheckBox* m_lighting;
    QDoubleSpinBox *m_ambient, *m_diffuse, *m_specular, *m_shininess;
    QDoubleSpinBox *m_gradientStep, *m_step;
    QCheckBox* m_jitter;
    std::array<QDoubleSpinBox*, 6> m_crop{};  // x0, x1, y0, y1, z0, z1: fractions of the box
    QCheckBox* m_clip;
    std::array<QDoubleSpinBox*, 3> m_clipNormal{};
    QDoubleSpinBox* m_clipDistance;
    IsoValueSlider* m_isoSlider;
    QDoubleSpinBox* m_isoBox;  // data units
    MergeKey m_isoDrag;        // the slider's current drag
    bool m_refreshing = false;
};

}  // namespace voxscope::ui
