#include "ui/panels/properties_panel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <glm/common.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ui/document/scene_document.h"
#include "ui/document/volume_facts.h"

namespace voxscope::ui {

namespace {

// The merge-key fields (ui/document/merge_key.h): the transform groups are 0 to 2, the Phong
// numbers one field after them.
constexpr int kMaterialField = 3;

QDoubleSpinBox* makeBox(double low, double high, double step, int decimals) {
    auto* box = new QDoubleSpinBox;
    box->setRange(low, high);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setKeyboardTracking(false);  // one edit per finished number, not per keystroke
    return box;
}

QColor toQColor(glm::vec3 c) { return QColor::fromRgbF(c.r, c.g, c.b); }

}  // namespace

PropertiesPanel::PropertiesPanel(SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document), m_name(new QLineEdit), m_colour(new QPushButton) {
    // With nothing selected the panel says how to select instead of showing empty fields.
    m_hint = new QLabel(tr("Nothing selected: click a node in a view or in the Scene panel."));
    m_hint->setObjectName("propertiesHint");
    m_hint->setWordWrap(true);
    m_hint->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_hint->setStyleSheet("color: palette(mid); padding: 8px;");
    m_fields = new QWidget;
    // One above the other in a stack, which is as large as the larger of the two: selecting
    // nothing must not narrow the dock, which would resize every view.
    m_pages = new QStackedWidget;
    m_pages->addWidget(m_fields);
    m_pages->addWidget(m_hint);
    auto* panel = new QVBoxLayout(this);
    panel->addWidget(m_pages);
    panel->addStretch();
    auto* form = new QFormLayout(m_fields);
    form->setContentsMargins(0, 0, 0, 0);
    m_form = form;
    form->addRow(tr("Name"), m_name);
    const char* groupNames[] = {QT_TR_NOOP("Translation"), QT_TR_NOOP("Rotation (deg)"),
                                QT_TR_NOOP("Scale")};
    for (int group = 0; group < 3; ++group) {
        auto* row = new QHBoxLayout;
        for (int axis = 0; axis < 3; ++axis) {
            QDoubleSpinBox* box = group == 1   ? makeBox(-360, 360, 5, 1)
                                  : group == 0 ? makeBox(-1000, 1000, 0.1, 3)
                                               : makeBox(0.001, 1000, 0.1, 3);
            m_transform[group][axis] = box;
            row->addWidget(box);
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, group] {
                if (!m_refreshing) {
                    applyTransform(group);
                }
            });
        }
        form->addRow(tr(groupNames[group]), row);
    }
    // A patient volume stored with left-handed axes stands in its node as a mirror (a scale of
    // -1): shown as one, with the scale's size in the boxes above.
    auto* mirrorRow = new QHBoxLayout;
    const char* axisNames[3] = {QT_TR_NOOP("x"), QT_TR_NOOP("y"), QT_TR_NOOP("z")};
    for (int axis = 0; axis < 3; ++axis) {
        m_mirror[std::size_t(axis)] = new QCheckBox(tr(axisNames[axis]));
        m_mirror[std::size_t(axis)]->setToolTip(
            tr("Mirror the node along its %1 axis").arg(tr(axisNames[axis])));
        mirrorRow->addWidget(m_mirror[std::size_t(axis)]);
        connect(m_mirror[std::size_t(axis)], &QCheckBox::toggled, this, [this] {
            if (!m_refreshing) {
                applyMirror();
            }
        });
    }
    mirrorRow->addStretch();
    form->addRow(tr("Mirror"), mirrorRow);
    form->addRow(tr("Colour"), m_colour);
    const char* phongNames[] = {QT_TR_NOOP("Ambient"), QT_TR_NOOP("Diffuse"),
                                QT_TR_NOOP("Specular"), QT_TR_NOOP("Shininess")};
    for (int i = 0; i < 4; ++i) {
        m_phong[i] = i < 3 ? makeBox(0, 1, 0.05, 2) : makeBox(1, 256, 4, 0);
        form->addRow(tr(phongNames[i]), m_phong[i]);
        connect(m_phong[i], &QDoubleSpinBox::valueChanged, this, [this] {
            if (!m_refreshing) {
                applyMaterial();
            }
        });
    }
    connect(m_name, &QLineEdit::editingFinished, this,
            [this] { m_document.rename(m_document.selected(), m_name->text()); });
    connect(m_colour, &QPushButton::clicked, this, &PropertiesPanel::chooseColour);
    // A volume node's data: what it holds, how large it is, its values in data units.
    const char* volumeRows[4] = {QT_TR_NOOP("Voxels"), QT_TR_NOOP("Size"), QT_TR_NOOP("Values"),
                                 QT_TR_NOOP("Note")};
    for (int row = 0; row < 4; ++row) {
        m_volumeFacts[row] = new QLabel;
        m_volumeFacts[row]->setWordWrap(true);
        m_volumeFacts[row]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(tr(volumeRows[row]), m_volumeFacts[row]);
    }
    connect(&m_document, &SceneDocument::volumeChanged, this, &PropertiesPanel::refresh);
    connect(&m_document, &SceneDocument::sceneChanged, this, &PropertiesPanel::refresh);
    connect(&m_document, &SceneDocument::selectionChanged, this, &PropertiesPanel::refresh);
    refresh();
}

void PropertiesPanel::refresh() {
    const core::NodeId id = m_document.selected();
    m_pages->setCurrentWidget(id == core::kNoNode ? m_hint : m_fields);
    if (id == core::kNoNode) {
        return;
    }
    m_refreshing = true;
    const core::SceneNode& node = m_document.scene().node(id);
    m_name->setText(QString::fromStdString(node.name));
    const glm::vec3 euler = glm::degrees(glm::eulerAngles(node.transform.rotation));
    const glm::vec3 values[3] = {node.transform.translation, euler, glm::abs(node.transform.scale)};
    for (int group = 0; group < 3; ++group) {
        for (int axis = 0; axis < 3; ++axis) {
            m_transform[group][axis]->setValue(values[group][axis]);
        }
    }
    for (int axis = 0; axis < 3; ++axis) {
        m_mirror[std::size_t(axis)]->setChecked(node.transform.scale[axis] < 0.0f);
    }
    // A volume's look is its transfer function: the material rows are for primitives.
    const bool primitive =
        node.kind != core::NodeKind::Volume && node.kind != core::NodeKind::Group;
    m_form->setRowVisible(m_colour, primitive);
    showVolumeFacts(node.kind == core::NodeKind::Volume, m_document.loadedVolume().volume.get());
    for (QDoubleSpinBox* box : m_phong) {
        m_form->setRowVisible(box, primitive);
    }
    const core::Material& m = node.material;
    m_colour->setStyleSheet(QString("background-color: %1").arg(toQColor(m.colour).name()));
    const float phong[4] = {m.ambient, m.diffuse, m.specular, m.shininess};
    for (int i = 0; i < 4; ++i) {
        m_phong[i]->setValue(phong[i]);
    }
    m_refreshing = false;
}

QString PropertiesPanel::volumeFact(int row) const {
    return m_volumeFacts[std::size_t(row)]->isVisibleTo(this)
               ? m_volumeFacts[std::size_t(row)]->text()
               : QString();
}

void PropertiesPanel::showVolumeFacts(bool volumeNode, const core::Volume* volume) {
    const VolumeFacts facts =
        volume ? volumeFacts(*volume) : VolumeFacts{tr("(not loaded)"), {}, {}};
    const QStringList& notes = m_document.loadedVolume().notes;
    const QString texts[4] = {facts.voxels, facts.size, facts.values,
                              volume ? notes.join("\n") : QString()};
    for (int row = 0; row < 4; ++row) {
        m_volumeFacts[row]->setText(texts[row]);
        // By the node's kind only, never by whether its data is there: the rows appearing and
        // going while a scene reopens over a shown volume resized the views at a moment that
        // crashed Mesa's glXSwapBuffers under Xvfb (in 5 of 8 runs; none with this).
        // The notes' row only where there are notes (the later volumes of a 4D file).
        m_form->setRowVisible(m_volumeFacts[row],
                              row < 3 ? volumeNode : volumeNode && !texts[row].isEmpty());
    }
}

void PropertiesPanel::applyTransform(int group) {
    const core::NodeId id = m_document.selected();
    if (id == core::kNoNode) {
        return;
    }
    core::Transform transform = m_document.scene().node(id).transform;
    const glm::vec3 v{float(m_transform[group][0]->value()), float(m_transform[group][1]->value()),
                      float(m_transform[group][2]->value())};
    if (group == 0) {
        transform.translation = v;
    } else if (group == 1) {
        transform.rotation = glm::quat(glm::radians(v));
    } else {
        transform.scale = v * mirrorSigns();
    }
    m_document.setTransform(id, transform, MergeKey::propertyField(id, group));
}

void PropertiesPanel::applyMirror() {
    const core::NodeId id = m_document.selected();
    if (id == core::kNoNode) {
        return;
    }
    core::Transform transform = m_document.scene().node(id).transform;
    transform.scale = glm::abs(transform.scale) * mirrorSigns();
    m_document.setTransform(id, transform);  // a click: a step of its own
}

glm::vec3 PropertiesPanel::mirrorSigns() const {
    glm::vec3 signs(1.0f);
    for (int axis = 0; axis < 3; ++axis) {
        signs[axis] = m_mirror[std::size_t(axis)]->isChecked() ? -1.0f : 1.0f;
    }
    return signs;
}

void PropertiesPanel::applyMaterial() {
    const core::NodeId id = m_document.selected();
    if (id == core::kNoNode) {
        return;
    }
    core::Material material = m_document.scene().node(id).material;
    material.ambient = float(m_phong[0]->value());
    material.diffuse = float(m_phong[1]->value());
    material.specular = float(m_phong[2]->value());
    material.shininess = float(m_phong[3]->value());
    m_document.setMaterial(id, material, MergeKey::propertyField(id, kMaterialField));
}

void PropertiesPanel::chooseColour() {
    const core::NodeId id = m_document.selected();
    if (id == core::kNoNode) {
        return;
    }
    core::Material material = m_document.scene().node(id).material;
    const QColor chosen = QColorDialog::getColor(toQColor(material.colour), this, tr("Colour"));
    if (chosen.isValid()) {
        material.colour = {float(chosen.redF()), float(chosen.greenF()), float(chosen.blueF())};
        m_document.setMaterial(id, material);
    }
}

}  // namespace voxscope::ui
