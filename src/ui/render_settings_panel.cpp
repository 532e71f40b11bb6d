#include "ui/render_settings_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

#include "ui/scene_document.h"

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
      m_jitter(new QCheckBox(tr("Jitter ray starts"))) {
    m_compositing->addItems({tr("Front to back"), tr("Back to front")});
    // In RenderMode's order. The assignment's MIP checkbox stays, as a shortcut to the second.
    m_mode->addItems({tr("Direct volume rendering"), tr("Maximum intensity"),
                      tr("Minimum intensity"), tr("Average intensity")});
    m_mode->setObjectName("renderModeBox");
    auto* form = new QFormLayout(this);
    form->addRow(m_mip);
    form->addRow(tr("Mode"), m_mode);
    form->addRow(tr("Compositing"), m_compositing);
    form->addRow(m_lighting);
    form->addRow(tr("Ambient"), m_ambient);
    form->addRow(tr("Diffuse"), m_diffuse);
    form->addRow(tr("Specular"), m_specular);
    form->addRow(tr("Shininess"), m_shininess);
    form->addRow(tr("Gradient step h (voxels)"), m_gradientStep);
    form->addRow(tr("Sample step (voxels)"), m_step);
    form->addRow(m_jitter);
    const auto changed = [this](MergeKey mergeKey) {
        if (!m_refreshing) {
            apply(mergeKey);
        }
    };
    for (QCheckBox* box : {m_lighting, m_jitter}) {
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
    for (QDoubleSpinBox* box :
         {m_ambient, m_diffuse, m_specular, m_shininess, m_gradientStep, m_step}) {
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [changed, key = MergeKey::renderSetting(field++)] { changed(key); });
    }
    connect(&m_document, &SceneDocument::renderSettingsChanged, this,
            &RenderSettingsPanel::refresh);
    refresh();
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
    // What does not apply is greyed out: the projections have no compositing order and no
    // lighting.
    const bool dvr = s.mode == core::RenderMode::DirectVolumeRendering;
    m_compositing->setEnabled(dvr);
    m_lighting->setEnabled(dvr);
    for (QDoubleSpinBox* box : {m_ambient, m_diffuse, m_specular, m_shininess, m_gradientStep}) {
        box->setEnabled(dvr && s.shading);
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
    m_document.setRenderSettings(s, mergeKey);
}

}  // namespace voxscope::ui
