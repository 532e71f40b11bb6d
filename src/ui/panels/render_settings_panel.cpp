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

}  // namespace

RenderSettingsPanel::RenderSettingsPanel(SceneDocument& document, QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_mip(new QCheckBox(tr("Maximum intensity projection"))),
      m_mode(new QComboBox),
      m_compositing(new QComboBox),
      m_lighting(new QCheckBox(tr("Lighting (Phong, central-difference gradients)"))),
      m_ambient(makeBox(0, 1, 0.05, 2)),
      m_diffuse(makeBox(0, 1, 0.05, 2)),
      m_specular(makeBox(0, 1, 0.05, 2)),
      m_shininess(makeBox(1, 256, 2, 0)),
      m_gradientStep(makeBox(0.25, 8, 0.25, 2)),
      m_step(makeBox(0.05, 4, 0.05, 2)),
      m_jitter(new QCheckBox(tr("Jitter ray starts"))),
      m_clip(new QCheckBox(tr("Clip plane (keep n . p >= d, node-local)"))),
      m_clipDistance(makeBox(-1, 1, 0.02, 3)),
      m_isoSlider(new IsoValueSlider),
      m_isoBox(makeBox(0, 255, 1, 1)) {
    m_compositing->addItems({tr("Front to back"), tr("Back to front")});
    // In RenderMode's order. The assignment's MIP checkbox stays, as a shortcut to the second.
    m_mode->addItems({tr("Direct volume rendering"), tr("Maximum intensity"),
                      tr("Minimum intensity"), tr("Average intensity"), tr("Isosurface")});
    m_mode->setObjectName("renderModeBox");
    m_isoBox->setObjectName("isoValueBox");
    m_isoBox->setKeyboardTracking(false);
    auto* form = new QFormLayout(this);
    form->addRow(m_mip);
    form->addRow(tr("Mode"), m_mode);
    form->addRow(tr("Iso value"), m_isoSlider);
    form->addRow(QString(), m_isoBox);
    form->addRow(tr("Compositing"), m_compositing);
    form->addRow(m_lighting);
    form->addRow(tr("Ambient"), m_ambient);
    form->addRow(tr("Diffuse"), m_diffuse);
    form->addRow(tr("Specular"), m_specular);
    form->addRow(tr("Shininess"), m_shininess);
    form->addRow(tr("Gradient step h (voxels)"), m_gradientStep);
    form->addRow(tr("Sample step (voxels)"), m_step);
    form->addRow(m_jitter);
    // The crop box: what part of the volume's box is rendered, per voxel axis.
    const char* axes[3] = {QT_TR_NOOP("Crop x"), QT_TR_NOOP("Crop y"), QT_TR_NOOP("Crop z")};
    for (int axis = 0; axis < 3; ++axis) {
        auto* row = new QHBoxLayout;
        for (int end = 0; end < 2; ++end) {
            m_crop[std::size_t(2 * axis + end)] = makeBox(0, 1, 0.05, 2);
            row->addWidget(m_crop[std::size_t(2 * axis + end)]);
        }
        form->addRow(tr(axes[axis]), row);
    }
    form->addRow(m_clip);
    auto* normalRow = new QHBoxLayout;
    for (QDoubleSpinBox*& box : m_clipNormal) {
        box = makeBox(-1, 1, 0.1, 2);
        normalRow->addWidget(box);
    }
    form->addRow(tr("Normal n"), normalRow);
    auto* distanceRow = new QHBoxLayout;
    distanceRow->addWidget(m_clipDistance);
    auto* flip = new QPushButton(tr("Flip side"));
    distanceRow->addWidget(flip);
    form->addRow(tr("Distance d"), distanceRow);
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
    const auto changed = [this](MergeKey mergeKey) {
        if (!m_refreshing) {
            apply(mergeKey);
        }
    };
    for (QCheckBox* box : {m_lighting, m_jitter, m_clip}) {
        connect(box, &QCheckBox::toggled, this, [changed] { changed({}); });
    }
    // The checkbox picks MIP or DVR in the mode box, whose change applies it.
    connect(m_mip, &QCheckBox::toggled, this, [this](bool checked) {
        if (!m_refreshing) {
            m_mode->setCurrentIndex(int(checked ? core::RenderMode::MaximumIntensityProjection
                                                : core::RenderMode::DirectVolumeRendering));
        }
    });
    connect(m_mode, &QComboBox::currentIndexChanged, this, [changed] { changed({}); });
    connect(m_compositing, &QComboBox::currentIndexChanged, this, [changed] { changed({}); });
    // Each spin box has its own merge key: its steps merge into one undo step, and an edit of
    // another field starts a new one.
    int field = 0;
    std::vector<QDoubleSpinBox*> boxes{m_ambient,   m_diffuse,      m_specular,
                                       m_shininess, m_gradientStep, m_step};
    boxes.insert(boxes.end(), m_crop.begin(), m_crop.end());
    boxes.insert(boxes.end(), m_clipNormal.begin(), m_clipNormal.end());
    boxes.push_back(m_clipDistance);
    for (QDoubleSpinBox* box : boxes) {
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [changed, key = MergeKey::renderSetting(field++)] { changed(key); });
    }
    constexpr int kIsoBoxField = 100;  // after the boxes numbered above
    connect(m_isoBox, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (!m_refreshing) {
            applyIso(value, MergeKey::renderSetting(kIsoBoxField));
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

void RenderSettingsPanel::refresh() {
    m_refreshing = true;
    const core::RenderSettings& s = m_document.renderSettings();
    m_mip->setChecked(s.mode == core::RenderMode::MaximumIntensityProjection);
    m_mode->setCurrentIndex(int(s.mode));
    m_compositing->setCurrentIndex(s.compositing == core::Compositing::BackToFront ? 1 : 0);
    m_lighting->setChecked(s.shading);
    m_ambient->setValue(s.phong.ambient);
    m_diffuse->setValue(s.phong.diffuse);
    m_specular->setValue(s.phong.specular);
    m_shininess->setValue(s.phong.shininess);
    m_gradientStep->setValue(s.gradientStepVoxels);
    m_step->setValue(s.stepVoxels);
    m_jitter->setChecked(s.jitter);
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
    if (volume) {
        const double isoValue = core::isoDataValue(s, *volume);
        m_isoBox->setValue(isoValue);
        m_isoSlider->setValue(isoValue);
    }
    m_isoBox->setEnabled(iso && volume);
    m_isoSlider->setEnabled(iso && volume);
    // What does not apply is greyed out: the projections have no compositing order and no
    // lighting, the isosurface has lighting but no order (one point a ray).
    const bool dvr = s.mode == core::RenderMode::DirectVolumeRendering;
    m_compositing->setEnabled(dvr);
    m_lighting->setEnabled(dvr || iso);
    for (QDoubleSpinBox* box : {m_ambient, m_diffuse, m_specular, m_shininess, m_gradientStep}) {
        box->setEnabled(core::shades(s));
    }
    m_refreshing = false;
}

void RenderSettingsPanel::apply(MergeKey mergeKey) {
    core::RenderSettings s = m_document.renderSettings();
    s.mode = core::RenderMode(m_mode->currentIndex());
    s.compositing = m_compositing->currentIndex() == 1 ? core::Compositing::BackToFront
                                                       : core::Compositing::FrontToBack;
    s.shading = m_lighting->isChecked();
    s.phong = {float(m_ambient->value()), float(m_diffuse->value()), float(m_specular->value()),
               float(m_shininess->value())};
    s.gradientStepVoxels = float(m_gradientStep->value());
    s.stepVoxels = float(m_step->value());
    s.jitter = m_jitter->isChecked();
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
    if (loaded.volume) {
        const core::DataUnits& units = loaded.volume->units();
        const double low = units.value(loaded.histogram.domain.low);
        const double high = units.value(loaded.histogram.domain.high);
        m_isoSlider->setHistogram(loaded.histogram, std::min(low, high), std::max(low, high));
        m_refreshing = true;
        m_isoBox->setRange(std::min(low, high), std::max(low, high));
        // Whole numbers where the stored steps are whole in data units (8-bit, HU), else 3.
        const bool whole =
            units.scale == std::round(units.scale) && units.offset == std::round(units.offset);
        m_isoBox->setDecimals(whole ? 0 : 3);
        m_isoBox->setSingleStep(whole ? 1.0 : (high - low) / 255.0);
        m_refreshing = false;
    }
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
