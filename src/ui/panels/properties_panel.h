#pragma once

#include <QWidget>
#include <array>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;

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

    /// The volume rows' texts (voxels, size, values); empty while hidden.
    QString volumeFact(int row) const;

private:
    void refresh();
    /// The volume rows, shown for a volume node (volume null: its data is not loaded).
    void showVolumeFacts(bool volumeNode, const core::Volume* volume);
    void applyTransform(int group);
    void applyMaterial();
    void chooseColour();

    SceneDocument& m_document;
    QLabel* m_hint;     // shown while nothing is selected
    QWidget* m_fields;  // shown while a node is
    QFormLayout* m_form;
    std::array<QLabel*, 3> m_volumeFacts{};  // voxels, size, values of a volume node
    QLineEdit* m_name;
    std::array<std::array<QDoubleSpinBox*, 3>, 3> m_transform;
    QPushButton* m_colour;
    std::array<QDoubleSpinBox*, 4> m_phong;  // ambient, diffuse, specular, shininess
    bool m_refreshing = false;
};

}  // namespace voxscope::ui
