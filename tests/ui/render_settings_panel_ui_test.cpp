// The render settings panel builds its controls from core::renderSettingFields(): each row's
// control edits its setting, with the row's range, and greys out where it does not apply.
// No window: the document is a QObject, the panel a widget that is never shown.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>

#include "core/scene/render_setting_fields.h"
#include "ui/document/scene_document.h"
#include "ui/panels/iso_value_slider.h"
#include "ui/panels/render_settings_panel.h"

namespace voxscope::ui {
namespace {

class RenderSettingsPanelTest : public testing::Test {
protected:
    QDoubleSpinBox* box(std::string_view key) {
        return qobject_cast<QDoubleSpinBox*>(m_panel.fieldControl(key));
    }
    QCheckBox* check(std::string_view key) {
        return qobject_cast<QCheckBox*>(m_panel.fieldControl(key));
    }
    const core::RenderSettings& settings() { return m_document.renderSettings(); }

    SceneDocument m_document;
    RenderSettingsPanel m_panel{m_document};
};

TEST_F(RenderSettingsPanelTest, EveryRowWithALabelHasAControlOfItsKindAndRange) {
    int shown = 0;
    for (const core::SettingField& field : core::renderSettingFields()) {
        QWidget* control = m_panel.fieldControl(field.key);
        if (field.label.empty()) {
            EXPECT_EQ(control, nullptr) << field.option;
            continue;
        }
        ASSERT_NE(control, nullptr) << field.key;
        ++shown;
        EXPECT_EQ(control->toolTip().toStdString(), field.help);
        switch (field.kind) {
            case core::SettingKind::Number:
                ASSERT_NE(box(field.key), nullptr) << field.key;
                EXPECT_FLOAT_EQ(float(box(field.key)->minimum()), field.low) << field.key;
                EXPECT_FLOAT_EQ(float(box(field.key)->maximum()), field.high) << field.key;
                EXPECT_FLOAT_EQ(float(box(field.key)->value()), field.get({})) << field.key;
                break;
            case core::SettingKind::Toggle:
                ASSERT_NE(check(field.key), nullptr) << field.key;
                EXPECT_EQ(check(field.key)->isChecked(), field.get({}) != 0.0f) << field.key;
                break;
            case core::SettingKind::Choice:
                ASSERT_NE(qobject_cast<QComboBox*>(control), nullptr) << field.key;
                EXPECT_EQ(qobject_cast<QComboBox*>(control)->count(), int(field.names.size()));
                break;
        }
    }
    // mode, compositing, shading, the four Phong terms, both steps, jitter.
    EXPECT_EQ(shown, 10);
    EXPECT_EQ(m_panel.fieldControl("mode"), m_panel.modeBox());
}

TEST_F(RenderSettingsPanelTest, ASpinBoxsStepsSetItsSettingAndAreOneUndoStep) {
    QDoubleSpinBox* step = box("step");
    ASSERT_NE(step, nullptr);
    step->stepBy(3);  // 0.5 + 3 x 0.05
    EXPECT_FLOAT_EQ(settings().stepVoxels, 0.65f);
    box("ambient")->stepBy(1);  // another box: a step of its own
    EXPECT_FLOAT_EQ(settings().phong.ambient, 0.15f);
    EXPECT_EQ(m_document.undoStack().count(), 2);
    m_document.undoStack().undo();
    m_document.undoStack().undo();
    EXPECT_EQ(settings(), core::RenderSettings());
    EXPECT_DOUBLE_EQ(step->value(), 0.5);
}

TEST_F(RenderSettingsPanelTest, AChangeOfTheDocumentShowsInItsControls) {
    core::RenderSettings changed;
    changed.phong.shininess = 40.0f;
    changed.gradientStepVoxels = 2.5f;
    changed.jitter = true;
    changed.compositing = core::Compositing::BackToFront;
    m_document.setRenderSettings(changed);
    EXPECT_DOUBLE_EQ(box("shininess")->value(), 40.0);
    EXPECT_DOUBLE_EQ(box("gradient_step")->value(), 2.5);
    EXPECT_TRUE(check("jitter")->isChecked());
    EXPECT_EQ(qobject_cast<QComboBox*>(m_panel.fieldControl("compositing"))->currentIndex(), 1);
}

TEST_F(RenderSettingsPanelTest, WhatDoesNotApplyIsGreyedOut) {
    // DVR, shaded: everything applies.
    EXPECT_TRUE(box("ambient")->isEnabled());
    EXPECT_TRUE(m_panel.fieldControl("compositing")->isEnabled());
    check("shading")->click();  // unshaded DVR: no Phong terms, no gradient step
    EXPECT_FALSE(settings().shading);
    EXPECT_FALSE(box("ambient")->isEnabled());
    EXPECT_FALSE(box("gradient_step")->isEnabled());
    EXPECT_TRUE(box("step")->isEnabled());
    EXPECT_TRUE(m_panel.fieldControl("compositing")->isEnabled());
    check("shading")->click();
    m_panel.modeBox()->setCurrentIndex(int(core::RenderMode::MaximumIntensityProjection));
    EXPECT_EQ(settings().mode, core::RenderMode::MaximumIntensityProjection);
    EXPECT_FALSE(check("shading")->isEnabled());
    EXPECT_FALSE(box("shininess")->isEnabled());
    EXPECT_FALSE(m_panel.fieldControl("compositing")->isEnabled());
    EXPECT_TRUE(check("jitter")->isEnabled());
    m_panel.modeBox()->setCurrentIndex(int(core::RenderMode::Isosurface));  // lit, no order
    EXPECT_TRUE(check("shading")->isEnabled());
    EXPECT_TRUE(box("shininess")->isEnabled());
    EXPECT_FALSE(m_panel.fieldControl("compositing")->isEnabled());
}

// File > New lets the volume go: the iso slider must not keep drawing its histogram, nor the
// box its range and value, over a scene that has no data.
TEST_F(RenderSettingsPanelTest, FileNewTakesTheOldVolumesHistogramAndIsoValueAway) {
    LoadedVolume loaded;
    loaded.volume = std::make_shared<const core::Volume>(glm::ivec3(2), glm::vec3(1.0f),
                                                         core::VoxelType::UInt16);
    loaded.histogram.domain = {0.0f, 4000.0f};
    loaded.histogram.counts.fill(10);
    loaded.source = "histogram";
    m_document.setVolume(loaded);
    core::RenderSettings iso;
    iso.mode = core::RenderMode::Isosurface;
    iso.isoValue = 2400.0f;
    m_document.setRenderSettings(iso);
    ASSERT_EQ(m_panel.isoSlider()->histogram().largestCount(), 10u);
    ASSERT_DOUBLE_EQ(m_panel.isoBox()->value(), 2400.0);
    ASSERT_DOUBLE_EQ(m_panel.isoBox()->maximum(), 4000.0);

    m_document.clear();
    EXPECT_EQ(m_panel.isoSlider()->histogram().largestCount(), 0u);
    EXPECT_DOUBLE_EQ(m_panel.isoSlider()->low(), 0.0);
    EXPECT_DOUBLE_EQ(m_panel.isoSlider()->high(), 255.0);
    EXPECT_DOUBLE_EQ(m_panel.isoBox()->minimum(), 0.0);
    EXPECT_DOUBLE_EQ(m_panel.isoBox()->maximum(), 255.0);
    EXPECT_NEAR(m_panel.isoBox()->value(), 127.5, 0.5);  // the box shows whole numbers
    EXPECT_DOUBLE_EQ(m_panel.isoSlider()->value(), 127.5);
    EXPECT_FALSE(m_panel.isoBox()->isEnabled());
}

}  // namespace
}  // namespace voxscope::ui
