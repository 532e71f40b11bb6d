#include "ui/panels/render_settings_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/document/scene_document.h"
#include "ui/panels/iso_value_slider.h"

namespace voxscope::ui {

namespace {

QDoubleSpinBox* makeBox(double low, double high, double step, int decimals) {
    auto* box = new QDoubleSpinBox;
    box->setRange(low, high);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    return box;
}

QString text(std::string_view words) {
    return QString::fromUtf8(words.data(), qsizetype(words.size()));
}

QWidget* makeControl(const core::SettingField& field) {
    QWidget* control = nullptr;
    switch (field.kind) {
        case core::SettingKind::Number:
            control = makeBox(field.low, field.high, field.step, field.decimals);
            break;
        case core::SettingKind::Toggle:
            control = new QCheckBox(text(field.label));
            break;
        case core::SettingKind::Choice: {
            auto* box = new QComboBox;
            for (const std::string_view label : field.labels) {
                box->addItem(text(label));
            }
            control = box;
            break;
        }
    }
    control->setToolTip(text(field.help));
    return control;
}

// The control's value as the row's float (SettingAccess).
float controlValue(const core::SettingField& field, const QWidget* control) {
    switch (field.kind) {
        case core::SettingKind::Number:
            return float(static_cast<const QDoubleSpinBox*>(control)->value());
        case core::SettingKind::Toggle:
            return static_cast<const QCheckBox*>(control)->isChecked() ? 1.0f : 0.0f;
        case core::SettingKind::Choice:
            return float(static_cast<const QComboBox*>(control)->currentIndex());
    }
    return 0.0f;
}

void showValue(const core::SettingField& field, QWidget* control, float value) {
    switch (field.kind) {
        case core::SettingKind::Number:
            static_cast<QDoubleSpinBox*>(control)->setValue(value);
            break;
        case core::SettingKind::Toggle:
            static_cast<QCheckBox*>(control)->setChecked(value != 0.0f);
            break;
        case core::SettingKind::Choice:
            static_cast<QComboBox*>(control)->setCurrentIndex(int(value));
            break;
    }
}

}  // namespace

RenderSettingsPanel::RenderSettingsPanel(SceneDocument& document, QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_clip(new QCheckBox(tr("Clip plane"))),
      m_clipDistance(makeBox(-1, 1, 0.02, 3)),
      m_isoSlider(new IsoValueSlider),
      m_isoBox(makeBox(0, 255, 1, 1)) {
    m_isoBox->setObjectName("isoValueBox");
    m_isoBox->setKeyboardTracking(false);
    auto* form = new QFormLayout(this);
    addFieldRows(*form);
    // The crop box: what part of the volume's box is rendered, per voxel axis.
    const char* axes[3] = {QT_TR_NOOP("Crop x"), QT_TR_NOOP("Crop y"), QT_TR_NOOP("Crop z")};
    for (int axis = 0; axis < 3; ++axis) {
        auto* row = new QHBoxLayout;
        for (int end = 0; end < 2; ++end) {
            m_crop[std::size_t(2 * axis + end)] = makeBox(0, 1, 0.05, 2);
            row->addWidget(m_crop[std::size_t(2 * axis + end)]);
        }
        form->addRow(tr(axes[axis]), row);
        form->labelForField(row)->setToolTip(
            tr("The part of the volume kept along this axis: from the first number to the "
               "second, as fractions of its box (0 to 1)"));
    }
    // The plane in words a user acts on; the formula stays in the tooltip for who wants it.
    m_clip->setToolTip(
        tr("Cuts the volume along a plane and keeps the side its normal points to (where "
           "n . p >= d, in the volume's own box, which the plane moves with)"));
    form->addRow(m_clip);
    auto* normalRow = new QHBoxLayout;
    for (QDoubleSpinBox*& box : m_clipNormal) {
        box = makeBox(-1, 1, 0.1, 2);
        normalRow->addWidget(box);
    }
    form->addRow(tr("Facing"), normalRow);
    form->labelForField(normalRow)->setToolTip(
        tr("The direction the kept side faces (x, y, z of the plane's normal n)"));
    auto* distanceRow = new QHBoxLayout;
    distanceRow->addWidget(m_clipDistance);
    auto* flip = new QPushButton(tr("Flip side"));
    flip->setToolTip(tr("Keep the other side of the plane instead"));
    distanceRow->addWidget(flip);
    form->addRow(tr("Offset"), distanceRow);
    form->labelForField(distanceRow)
        ->setToolTip(
            tr("How far the plane lies from the volume's centre along the facing direction (d)"));
    connect(flip, &QPushButton::clicked, this, &RenderSettingsPanel::flipClip);
    // A cut is applied when its number is entered, not at each key: on the way to 0.55 a face
    // would pass "0", behind its opposite face, and be refused.
    for (QDoubleSpinBox* box : m_crop) {
        box->setKeyboardTracking(false);
    }
    for (QDoubleSpinBox* box : m_clipNormal) {
        box->setKeyboardTracking(false);
    }
    m_clipDistance->setKeyboardTracking(false);
    connect(m_clip, &QCheckBox::toggled, this, [this] {
        if (!m_refreshing) {
            apply({});
        }
    });
    // Each spin box has its own merge key: its steps merge into one undo step, and an edit of
    // another field starts a new one. The cut's boxes are numbered after the table's rows.
    int field = int(core::renderSettingFields().size());
    std::vector<QDoubleSpinBox*> boxes(m_crop.begin(), m_crop.end());
    boxes.insert(boxes.end(), m_clipNormal.begin(), m_clipNormal.end());
    boxes.push_back(m_clipDistance);
    for (QDoubleSpinBox* box : boxes) {
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this, key = MergeKey::renderSetting(field++)] {
                    if (!m_refreshing) {
                        apply(key);
                    }
                });
    }
    connect(m_isoBox, &QDoubleSpinBox::valueChanged, this,
            [this, key = MergeKey::renderSetting(field)](double value) {
                if (!m_refreshing) {
                    applyIso(value, key);
                }
            });
    connect(m_isoSlider, &IsoValueSlider::valueDragged, this, [this](double value, bool pressed) {
        if (pressed) {
            m_isoDrag = MergeKey::renderSettingDrag();
        }
        applyIso(value, m_isoDrag);
    });
    connect(&m_document, &SceneDocument::renderSettingsChanged, this,
            &RenderSettingsPanel::refresh);
    connect(&m_document, &SceneDocument::volumeChanged, this, &RenderSettingsPanel::refreshVolume);
    refreshVolume();
}

void RenderSettingsPanel::addFieldRows(QFormLayout& form) {
    const std::span<const core::SettingField> fields = core::renderSettingFields();
    const core::SettingField* mode = core::settingFieldWithKey("mode");
    m_fields.assign(fields.size(), nullptr);
    for (std::size_t row = 0; row < fields.size(); ++row) {
        const core::SettingField& field = fields[row];
        if (field.label.empty()) {
            continue;
        }
        QWidget* control = makeControl(field);
        m_fields[row] = control;
        connectField(field, control, int(row));
        if (&field == mode) {
            // The iso value belongs with the mode that uses it.
            m_mode = static_cast<QComboBox*>(control);
            m_mode->setObjectName("renderModeBox");
            form.addRow(text(field.label), control);
            form.addRow(tr("Iso value"), m_isoSlider);
            form.addRow(QString(), m_isoBox);
        } else if (field.kind == core::SettingKind::Toggle) {
            form.addRow(control);
        } else {
            form.addRow(text(field.label), control);
        }
    }
}

QWidget* RenderSettingsPanel::fieldControl(std::string_view key) const {
    const core::SettingField* field = core::settingFieldWithKey(key);
    return field ? m_fields[std::size_t(field - core::renderSettingFields().data())] : nullptr;
}

void RenderSettingsPanel::connectField(const core::SettingField& field, QWidget* control,
                                       int fieldNumber) {
    const auto changed = [this](MergeKey mergeKey) {
        if (!m_refreshing) {
            apply(mergeKey);
        }
    };
    switch (field.kind) {
        case core::SettingKind::Number:
            // A spin box's steps merge into one undo step.
            connect(static_cast<QDoubleSpinBox*>(control), &QDoubleSpinBox::valueChanged, this,
                    [changed, key = MergeKey::renderSetting(fieldNumber)] { changed(key); });
            break;
        case core::SettingKind::Toggle:
            connect(static_cast<QCheckBox*>(control), &QCheckBox::toggled, this,
                    [changed] { changed({}); });
            break;
        case core::SettingKind::Choice:
            connect(static_cast<QComboBox*>(control), &QComboBox::currentIndexChanged, this,
                    [changed] { changed({}); });
            break;
    }
}

void RenderSettingsPanel::refresh() {
    m_refreshing = true;
    const core::RenderSettings& s = m_document.renderSettings();
    // What does not apply is greyed out: the projections have no compositing order and no
    // lighting, the isosurface has lighting but no order (one point a ray).
    const std::span<const core::SettingField> fields = core::renderSettingFields();
    for (std::size_t row = 0; row < fields.size(); ++row) {
        if (m_fields[row]) {
            showValue(fields[row], m_fields[row], fields[row].get(s));
            m_fields[row]->setEnabled(fields[row].appliesTo(s));
        }
    }
    for (int axis = 0; axis < 3; ++axis) {
        m_crop[std::size_t(2 * axis)]->setValue(s.crop.low[axis]);
        m_crop[std::size_t(2 * axis + 1)]->setValue(s.crop.high[axis]);
        m_clipNormal[std::size_t(axis)]->setValue(s.clip.normal[axis]);
        m_clipNormal[std::size_t(axis)]->setEnabled(s.clip.enabled);
    }
    m_clip->setChecked(s.clip.enabled);
    m_clipDistance->setValue(s.clip.distance);
    m_clipDistance->setEnabled(s.clip.enabled);
    const core::Volume* volume = m_document.loadedVolume().volume.get();
    const bool iso = s.mode == core::RenderMode::Isosurface;
    const double middle = 0.5 * (m_isoSlider->low() + m_isoSlider->high());
    const double isoValue = volume ? double(core::isoDataValue(s, *volume))
                                   : (s.isoValue ? double(*s.isoValue) : middle);
    m_isoBox->setValue(isoValue);
    m_isoSlider->setValue(isoValue);
    m_isoBox->setEnabled(iso && volume);
    m_isoSlider->setEnabled(iso && volume);
    m_refreshing = false;
}

void RenderSettingsPanel::apply(MergeKey mergeKey) {
    core::RenderSettings s = m_document.renderSettings();
    const std::span<const core::SettingField> fields = core::renderSettingFields();
    for (std::size_t row = 0; row < fields.size(); ++row) {
        if (m_fields[row]) {
            fields[row].set(s, controlValue(fields[row], m_fields[row]));
        }
    }
    core::CropBox crop;
    core::ClipPlane clip{m_clip->isChecked(), {}, float(m_clipDistance->value())};
    for (int axis = 0; axis < 3; ++axis) {
        crop.low[axis] = float(m_crop[std::size_t(2 * axis)]->value());
        crop.high[axis] = float(m_crop[std::size_t(2 * axis + 1)]->value());
        clip.normal[axis] = float(m_clipNormal[std::size_t(axis)]->value());
    }
    if (!crop.isValid() || clip.normal == glm::vec3(0.0f)) {
        refresh();  // a face past its opposite one, or no normal: the last valid cut stays
        return;
    }
    s.crop = crop;
    s.clip = clip;
    m_document.setRenderSettings(s, mergeKey);
}

void RenderSettingsPanel::refreshVolume() {
    const LoadedVolume& loaded = m_document.loadedVolume();
    // Without a volume (File > New) the slider and box go back to the empty default domain:
    // a previous volume's histogram and iso value there would describe data no longer open.
    const core::Histogram histogram = loaded.volume ? loaded.histogram : core::Histogram{};
    const core::DataUnits units = loaded.volume ? loaded.volume->units() : core::DataUnits{};
    const double low = units.value(histogram.domain.low);
    const double high = units.value(histogram.domain.high);
    m_isoSlider->setHistogram(histogram, std::min(low, high), std::max(low, high));
    m_refreshing = true;
    m_isoBox->setRange(std::min(low, high), std::max(low, high));
    // Whole numbers where the stored steps are whole in data units (8-bit, HU), else 3.
    const bool whole =
        units.scale == std::round(units.scale) && units.offset == std::round(units.offset);
    m_isoBox->setDecimals(whole ? 0 : 3);
    m_isoBox->setSingleStep(whole ? 1.0 : (high - low) / 255.0);
    m_refreshing = false;
    refresh();
}

void RenderSettingsPanel::applyIso(double value, MergeKey mergeKey) {
    core::RenderSettings s = m_document.renderSettings();
    s.isoValue = float(value);
    m_document.setRenderSettings(s, mergeKey);
}

void RenderSettingsPanel::flipClip() {
    core::RenderSettings s = m_document.renderSettings();
    s.clip = s.clip.flipped();
    m_document.setRenderSettings(s, {});
}

}  // namespace voxscope::ui
