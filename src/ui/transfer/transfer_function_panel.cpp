#include "ui/transfer/transfer_function_panel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "core/base/input_error.h"
#include "core/io/transfer_function_io.h"
#include "ui/document/scene_document.h"
#include "ui/transfer/gradient_opacity_editor.h"
#include "ui/transfer/preset_gallery.h"
#include "ui/transfer/transfer_function_editor.h"
#include "ui/transfer/value_axis.h"

namespace voxscope::ui {

namespace {
constexpr const char* kPresetFilter =
    "Transfer functions (ParaView presets) (*.json);;All files (*)";
}

TransferFunctionPanel::TransferFunctionPanel(SceneDocument& document, QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_editor(new TransferFunctionEditor(document)),
      m_logarithmic(new QCheckBox(tr("Log histogram"))) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_editor, 0, Qt::AlignHCenter);
    m_axis = new ValueAxis(document, *m_editor);
    layout->addWidget(m_axis, 0, Qt::AlignHCenter);
    // What the function says at the mouse, in the volume's data units.
    m_readout = new QLabel;
    layout->addWidget(m_readout, 0, Qt::AlignHCenter);
    connect(m_editor, &TransferFunctionEditor::hovered, this, &TransferFunctionPanel::showEntry);

    auto* channels = new QHBoxLayout;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
        m_channelBoxes[c] = new QCheckBox(names[c]);
        m_channelBoxes[c]->setChecked(true);
        m_channelBoxes[c]->setToolTip(c < 3
                                          ? tr("Drawing in the editor changes this colour channel")
                                          : tr("Drawing in the editor changes the opacity"));
        channels->addWidget(m_channelBoxes[c]);
        connect(m_channelBoxes[c], &QCheckBox::toggled, this,
                [this] { m_editor->setChannels(checkedChannels()); });
    }
    channels->addStretch();
    channels->addWidget(m_logarithmic);
    m_logarithmic->setChecked(m_editor->logarithmic());
    m_logarithmic->setToolTip(
        tr("Bar heights as log(1 + count): the tissue shows beside a CT's air"));
    connect(m_logarithmic, &QCheckBox::toggled, m_editor, &TransferFunctionEditor::setLogarithmic);
    layout->addLayout(channels);

    m_gradientOpacityBox = new QCheckBox(tr("Gradient opacity"));
    m_gradientOpacityBox->setToolTip(
        tr("Opacity times a factor of the gradient magnitude (DVR): boundaries stand out"));
    m_gradientOpacityEditor = new GradientOpacityEditor(document);
    layout->addWidget(m_gradientOpacityBox);
    layout->addWidget(m_gradientOpacityEditor, 0, Qt::AlignHCenter);
    const auto showGradientOpacity = [this] {
        const bool on = m_document.renderSettings().gradientOpacity.enabled();
        const QSignalBlocker blocker(m_gradientOpacityBox);
        m_gradientOpacityBox->setChecked(on);
        m_gradientOpacityEditor->setVisible(on);
    };
    showGradientOpacity();
    connect(&document, &SceneDocument::renderSettingsChanged, this, showGradientOpacity);
    connect(m_gradientOpacityBox, &QCheckBox::toggled, this,
            &TransferFunctionPanel::setGradientOpacityOn);

    auto* buttons = new QGridLayout;
    auto* save = new QPushButton(tr("Save..."));
    auto* load = new QPushButton(tr("Load..."));
    auto* smoothButton = new QPushButton(tr("Smooth"));
    auto* resetButton = new QPushButton(tr("Reset"));
    save->setToolTip(tr("Write the transfer function to a file (a ParaView preset, JSON)"));
    load->setToolTip(tr("Read a transfer function from a file"));
    smoothButton->setToolTip(tr("Smooth the checked channels' curves (one undo step)"));
    resetButton->setToolTip(tr("The checked channels back to a straight ramp, and no peaks"));
    buttons->addWidget(save, 0, 0);
    buttons->addWidget(load, 0, 1);
    buttons->addWidget(smoothButton, 1, 0);
    buttons->addWidget(resetButton, 1, 1);
    // Zoom is a view (the wheel over the editor, Shift+wheel or a middle drag pans); setting the
    // range is the edit, as Slicer keeps them apart.
    m_resetZoomButton = new QPushButton(tr("Reset zoom"));
    m_resetZoomButton->setToolTip(tr("Show the whole range (or double-click the middle button)"));
    m_rangeToViewButton = new QPushButton(tr("Set range to view"));
    m_rangeToViewButton->setToolTip(
        tr("The function covers only the values in view, with 256 entries over them"));
    buttons->addWidget(m_resetZoomButton, 2, 0);
    buttons->addWidget(m_rangeToViewButton, 2, 1);
    const auto enableZoomButtons = [this] {
        m_resetZoomButton->setEnabled(m_editor->isZoomed());
        m_rangeToViewButton->setEnabled(m_editor->isZoomed());
    };
    enableZoomButtons();
    connect(m_editor, &TransferFunctionEditor::viewChanged, this, enableZoomButtons);
    connect(m_resetZoomButton, &QPushButton::clicked, m_editor, &TransferFunctionEditor::resetZoom);
    connect(m_rangeToViewButton, &QPushButton::clicked, this,
            &TransferFunctionPanel::setRangeToView);
    m_peakColourButton = new QPushButton(tr("Peak colour..."));
    m_peakColourButton->setToolTip(
        tr("Ctrl+click on the volume adds a peak of this colour and opacity at the value there"));
    setPeakColour(m_peakColour);
    connect(m_peakColourButton, &QPushButton::clicked, this, [this] {
        const QColor colour = QColorDialog::getColor(m_peakColour, this, tr("Peak colour"),
                                                     QColorDialog::ShowAlphaChannel);
        if (colour.isValid()) {
            setPeakColour(colour);
        }
    });
    buttons->addWidget(m_peakColourButton, 4, 0, 1, 2);
    m_presetsButton = new QPushButton(tr("Presets..."));
    m_presetsButton->setToolTip(
        tr("Automatic, Voxscope's and 3D Slicer's presets, each shown on this volume"));
    buttons->addWidget(m_presetsButton, 3, 0, 1, 2);
    layout->addLayout(buttons);
    layout->addStretch();

    connect(smoothButton, &QPushButton::clicked, this, &TransferFunctionPanel::smooth);
    connect(resetButton, &QPushButton::clicked, this, &TransferFunctionPanel::reset);
    connect(m_presetsButton, &QPushButton::clicked, this,
            &TransferFunctionPanel::openPresetGallery);
    connect(save, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Save transfer function"), {}, tr(kPresetFilter));
        if (!path.isEmpty()) {
            saveTo(path);
        }
    });
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Load transfer function"), {}, tr(kPresetFilter));
        if (!path.isEmpty()) {
            loadFrom(path);
        }
    });
}

void TransferFunctionPanel::showEntry(int entry) {
    const std::optional<double> value =
        entry < 0 ? std::nullopt : entryDataValue(m_document, entry);
    if (!value) {
        m_readout->clear();
        return;
    }
    const glm::vec4 rgba = m_document.transferFunction().entry(entry);
    m_readout->setText(tr("value %1: opacity %2, colour %3 %4 %5")
                           .arg(QString::number(*value, 'g', 6))
                           .arg(rgba.a, 0, 'f', 3)
                           .arg(rgba.r, 0, 'f', 2)
                           .arg(rgba.g, 0, 'f', 2)
                           .arg(rgba.b, 0, 'f', 2));
}

core::Channels TransferFunctionPanel::checkedChannels() const {
    return {m_channelBoxes[0]->isChecked(), m_channelBoxes[1]->isChecked(),
            m_channelBoxes[2]->isChecked(), m_channelBoxes[3]->isChecked()};
}

void TransferFunctionPanel::smooth() {
    core::TransferFunction function = m_document.baseTransferFunction();  // peaks stay Gaussian
    function.smooth(checkedChannels());
    m_document.setTransferFunction(function, tr("Smooth the transfer function"));
}

void TransferFunctionPanel::reset() {
    // Reset starts clean: the checked channels of the base go back to the ramp, and the peaks
    // go (they are not per channel).
    TransferState state = m_document.transferState();
    state.function.reset(checkedChannels());
    state.peaks.clear();
    m_document.setTransferState(state, tr("Reset the transfer function"));
}

void TransferFunctionPanel::setRangeToView() {
    const std::optional<double> low = entryDataValue(m_document, m_editor->viewStart());
    const std::optional<double> high = entryDataValue(m_document, m_editor->viewEnd());
    if (!m_editor->isZoomed() || !low || !high) {
        return;
    }
    // The same colours at the same values in view, now with all 256 entries over them.
    // The base is resampled; the peaks, in data units, stay where they are.
    const core::TransferFunction& before = m_document.baseTransferFunction();
    core::TransferFunction function;
    const double span = m_editor->viewEnd() - m_editor->viewStart();
    for (int i = 0; i < core::kTransferEntryCount; ++i) {
        const double position = m_editor->viewStart() + span * i / (core::kTransferEntryCount - 1);
        function.setEntry(i, before.lookup(float(position)));
    }
    m_editor->resetZoom();
    m_document.setTransferState(
        {function, core::DataRange{*low, *high}, m_document.transferPeaks()},
        tr("Set the range to the view"));
}

void TransferFunctionPanel::setPeakColour(const QColor& colour) {
    m_peakColour = colour;
    QPixmap swatch(16, 16);
    swatch.fill(QColor(colour.red(), colour.green(), colour.blue()));
    m_peakColourButton->setIcon(QIcon(swatch));
}

void TransferFunctionPanel::addTransferPeakAt(double dataValue) {
    const core::DataRange range = m_document.transferRange();
    const glm::vec4 colour(m_peakColour.redF(), m_peakColour.greenF(), m_peakColour.blueF(),
                           m_peakColour.alphaF());
    m_document.addTransferPeak(dataValue, colour, kPeakWidth * (range.high - range.low));
}

void TransferFunctionPanel::setGradientOpacityOn(bool on) {
    core::GradientOpacity function = m_document.renderSettings().gradientOpacity;
    if (on && function == core::GradientOpacity()) {
        // Never drawn: a first function that fades the insides of homogeneous regions, over
        // the volume's own range of magnitudes.
        const LoadedVolume& loaded = m_document.loadedVolume();
        const float largest =
            loaded.volume && loaded.gradients
                ? core::largestGradientMagnitude(*loaded.gradients, *loaded.volume)
                : 0.0f;
        function = core::GradientOpacity::boundaryRamp(largest);
    }
    function.setEnabled(on);
    m_document.setGradientOpacity(function,
                                  on ? tr("Gradient opacity on") : tr("Gradient opacity off"));
}

PresetGallery* TransferFunctionPanel::openPresetGallery() {
    if (!m_gallery) {
        m_gallery = new PresetGallery(m_document, this);
    }
    m_gallery->show();
    m_gallery->raise();
    m_gallery->activateWindow();
    return m_gallery;
}

bool TransferFunctionPanel::saveTo(const QString& path) {
    try {
        // x in data units over the function's range (contracts section 5).
        core::writeTransferFunction(path.toStdString(), m_document.transferFunction(),
                                    QFileInfo(path).completeBaseName().toStdString(),
                                    m_document.transferRange());
        return true;
    } catch (const core::InputError& e) {
        QMessageBox::warning(this, tr("Cannot save transfer function"),
                             QString::fromStdString(e.what()));
        return false;
    }
}

bool TransferFunctionPanel::loadFrom(const QString& path) {
    try {
        const auto loaded = core::readTransferFunction(path.toStdString());
        // A loaded file starts clean: its entries, no peaks over them, the range kept.
        m_document.setTransferState({loaded.function, m_document.transferState().range, {}},
                                    tr("Load transfer function"));
        return true;
    } catch (const core::InputError& e) {
        QMessageBox::warning(this, tr("Cannot load transfer function"),
                             QString::fromStdString(e.what()));
        return false;
    }
}

}  // namespace voxscope::ui
