#pragma once

#include <QColor>
#include <QWidget>
#include <array>

#include "core/transfer/transfer_function.h"

class QCheckBox;
class QLabel;
class QPushButton;

namespace voxscope::ui {

class GradientOpacityEditor;
class PresetGallery;
class SceneDocument;
class TransferFunctionEditor;
class ValueAxis;

/// The editor with its controls: the R, G, B, A check boxes that choose the curves an edit
/// touches, a logarithmic histogram switch, and Save, Load, Smooth and Reset (Smooth and Reset
/// touch only the checked curves), Presets... (the gallery), and under the editor the value axis in
/// the volume's data units with a readout of the entry under the mouse. Undo and redo are the Edit
/// menu's.
class TransferFunctionPanel : public QWidget {
    Q_OBJECT

public:
    explicit TransferFunctionPanel(SceneDocument& document, QWidget* parent = nullptr);

    TransferFunctionEditor* editor() const { return m_editor; }
    QCheckBox* channelBox(int channel) const { return m_channelBoxes[channel]; }
    QCheckBox* logarithmicBox() const { return m_logarithmic; }
    const ValueAxis* valueAxis() const { return m_axis; }
    QLabel* readout() const { return m_readout; }
    core::Channels checkedChannels() const;

    /// Smooth changes the base under the peaks; Reset sets the checked channels of the base
    /// back to the ramp and removes the peaks, as a loaded file starts without any.
    void smooth();
    void reset();
    /// false (with a message) when the file cannot be written or read; a failed load keeps
    /// the current function.
    bool saveTo(const QString& path);
    bool loadFrom(const QString& path);
    /// Presets...: shows the gallery (made at the first call, then kept with its loaded files).
    PresetGallery* openPresetGallery();
    QPushButton* presetsButton() const { return m_presetsButton; }
    /// The function over the editor's zoomed view only, resampled there, as one undo step; the
    /// zoom goes back to the whole (new) range. Nothing unzoomed.
    void setRangeToView();
    /// One undoable edit: a Gaussian peak at dataValue (data units) in the peak colour, its
    /// standard deviation kPeakWidth of the range (what a Ctrl+click on the volume asks for; a
    /// slice view can call it with the value under its cursor).
    void addTransferPeakAt(double dataValue);
    static constexpr double kPeakWidth = 0.02;
    QColor peakColour() const { return m_peakColour; }
    void setPeakColour(const QColor& colour);
    QPushButton* rangeToViewButton() const { return m_rangeToViewButton; }
    /// The fifth curve: the check box switches gradient opacity on and off (an undo step each)
    /// and shows its editor under the transfer-function editor while it is on.
    QCheckBox* gradientOpacityBox() const { return m_gradientOpacityBox; }
    GradientOpacityEditor* gradientOpacityEditor() const { return m_gradientOpacityEditor; }
    void setGradientOpacityOn(bool on);

private:
    void showEntry(int entry);

    SceneDocument& m_document;
    TransferFunctionEditor* m_editor;
    std::array<QCheckBox*, 4> m_channelBoxes{};
    QCheckBox* m_logarithmic;
    ValueAxis* m_axis = nullptr;
    QLabel* m_readout = nullptr;
    QPushButton* m_presetsButton = nullptr;
    QPushButton* m_resetZoomButton = nullptr;
    QPushButton* m_peakColourButton = nullptr;
    // A light blue, apart from the automatic function's reds and whites, so that a first peak
    // stands out; 0.6 opaque a voxel, so that it shows without hiding all behind it.
    QColor m_peakColour = QColor::fromRgbF(0.35f, 0.8f, 1.0f, 0.6f);
    QPushButton* m_rangeToViewButton = nullptr;
    PresetGallery* m_gallery = nullptr;
    QCheckBox* m_gradientOpacityBox = nullptr;
    GradientOpacityEditor* m_gradientOpacityEditor = nullptr;
};

}  // namespace voxscope::ui
