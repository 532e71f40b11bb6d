#pragma once

#include <QWidget>
#include <array>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

class QCheckBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;

namespace voxscope::ui {

class SceneDocument;

/// The selected node's numbers: name, translation, rotation (Euler angles in degrees, applied
/// x then y then z), scale, colour and Phong material. Every change is an undoable edit;
/// successive changes of one field of one node merge into one undo step.
class PropertiesPanel : public QWidget {
    Q_OBJECT

public:
    explicit PropertiesPanel(SceneDocument& document, QWidget* parent = nullptr);

    /// For tests and the main window: the spin box of a transform component.
    /// group 0 translation, 1 rotation, 2 scale; axis 0..2.
    QDoubleSpinBox* transformBox(int group, int axis) const { return m_transform[group][axis]; }
    /// The Mirror row's box of an axis: a negative scale shows as a mirror and a size, never
    /// as a number the scale boxes' minimum would clamp.
    QCheckBox* mirrorBox(int axis) const { return m_mirror[std::size_t(axis)]; }

    /// The volume rows' texts (voxels, size, values, the file's notes); empty while hidden.
    QString volumeFact(int row) const;

private:
    void refresh();
    /// The volume rows, shown for a volume node (volume null: its data is not loaded).
    void showVolumeFacts(bool volumeNode, const core::Volume* volume);
    void applyTransform(int group);
    void applyMirror();
    /// The scale's signs: the Mirror row's boxes.
    glm::vec3 mirrorSigns() const;
    void applyMaterial();
    void chooseColour();

    SceneDocument& m_document;
    QLabel* m_hint;           // shown while nothing is selected
    QWidget* m_fields;        // shown while a node is
    QStackedWidget* m_pages;  // the hint or the fields
    QFormLayout* m_form;
    std::array<QLabel*, 4> m_volumeFacts{};  // voxels, size, values, notes of a volume node
    QLineEdit* m_name;
    std::array<std::array<QDoubleSpinBox*, 3>, 3> m_transform;  // the scale's: magnitudes
    std::array<QCheckBox*, 3> m_mirror{};
    QPushButton* m_colour;
    std::array<QDoubleSpinBox*, 4> m_phong;  // ambient, diffuse, specular, shininess
    bool m_refreshing = false;
};

}  // namespace voxscope::ui
