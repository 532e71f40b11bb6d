#pragma once

#include <QWidget>
#include <array>
#include <string_view>
#include <vector>

#include "core/scene/render_setting_fields.h"

#include "ui/document/merge_key.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;

namespace voxscope::ui {

class IsoValueSlider;
class SceneDocument;

/// How the volume is drawn: a control for each render setting of core::renderSettingFields()
/// (the mode, compositing, Phong lighting and its coefficients, the steps, jitter), the iso
/// value, the crop box and the clip plane. Every change shows in all views at once.
class RenderSettingsPanel : public QWidget {
    Q_OBJECT

public:
    explicit RenderSettingsPanel(SceneDocument& document, QWidget* parent = nullptr);

    QComboBox* modeBox() const { return m_mode; }
    QDoubleSpinBox* cropBox(int index) const { return m_crop[std::size_t(index)]; }
    QCheckBox* clipBox() const { return m_clip; }
    QDoubleSpinBox* clipDistanceBox() const { return m_clipDistance; }
    /// The control of the row of core::renderSettingFields() with this scene-file key (a
    /// QDoubleSpinBox, QCheckBox or QComboBox by its kind); null where the panel shows none.
    QWidget* fieldControl(std::string_view key) const;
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

    /// A control for each row of core::renderSettingFields() that has a label, in the form.
    void addFieldRows(QFormLayout& form);
    void connectField(const core::SettingField& field, QWidget* control, int fieldNumber);

    SceneDocument& m_document;
    QComboBox* m_mode = nullptr;     // RenderMode, by index: the "mode" row's control
    std::vector<QWidget*> m_fields;  // by row of core::renderSettingFields(); null: not shown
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
