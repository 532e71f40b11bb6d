#pragma once

#include <QWidget>
#include <array>

#include "core/transfer/transfer_function.h"

class QCheckBox;
class QLabel;
class QPushButton;

namespace voxscope::ui {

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

    void smooth();
    void reset();
    /// false (with a message) when the file cannot be written or read; a failed load keeps
    /// the current function.
    bool saveTo(const QString& path);
    bool loadFrom(const QString& path);
    /// Presets...: shows the gallery (made at the first call, then kept with its loaded files).
    PresetGallery* openPresetGallery();
    QPushButton* presetsButton() const { return m_presetsButton; }

private:
    void showEntry(int entry);

    SceneDocument& m_document;
    TransferFunctionEditor* m_editor;
    std::array<QCheckBox*, 4> m_channelBoxes{};
    QCheckBox* m_logarithmic;
    ValueAxis* m_axis = nullptr;
    QLabel* m_readout = nullptr;
    QPushButton* m_presetsButton = nullptr;
    PresetGallery* m_gallery = nullptr;
};

}  // namespace voxscope::ui
