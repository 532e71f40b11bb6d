#pragma once

#include <QWidget>

#include "ui/merge_key.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace voxscope::ui {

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

private:
    void refresh();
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
    bool m_refreshing = false;
};

}  // namespace voxscope::ui
