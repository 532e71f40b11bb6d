#pragma once

#include <QDialog>
#include <QImage>
#include <optional>
#include <vector>

#include "ui/transfer/transfer_presets.h"

class QLabel;
class QListWidget;
class QPushButton;

namespace voxscope::ui {

class PresetThumbnails;
class SceneDocument;

/// Applies the look as one undo step named `text` (the function and, where the preset has its
/// own lighting, the render settings together).
void applyLook(SceneDocument& document, const PresetLook& look, const QString& text);

/// The transfer-function panel's gallery: Automatic, the ramp, Voxscope's presets and those of
/// any Slicer presets.xml the user loads, each with a thumbnail of the current volume under it
/// (PresetThumbnails, on a thread of its own). A click applies one as one undo step, and the
/// gallery stays open to try the next. Thumbnails are made again when the volume changes.
class PresetGallery : public QDialog {
    Q_OBJECT

public:
    explicit PresetGallery(SceneDocument& document, QWidget* parent = nullptr);
    ~PresetGallery() override;

    int presetCount() const { return int(m_presets.size()); }
    const TransferPreset& preset(int index) const { return m_presets[std::size_t(index)]; }
    /// The first preset with this name, or -1.
    int indexOf(const QString& name) const;
    /// Applies the preset to the document's volume (nothing without one).
    void choose(int index);
    /// false, with a message, when the file is no presets.xml; its presets join the gallery.
    bool loadPresetFile(const QString& path);

    QListWidget* list() const { return m_list; }
    /// The thumbnail shown for a preset; null until it has been rendered.
    QImage thumbnail(int index) const { return m_thumbnails[std::size_t(index)]; }
    PresetThumbnails* thumbnails() const { return m_renderer; }

protected:
    void showEvent(QShowEvent* event) override;

private:
    void addItems(std::size_t first);
    void renderThumbnails();
    void showThumbnail(int index, const QImage& image);

    SceneDocument& m_document;
    std::vector<TransferPreset> m_presets;
    std::vector<QImage> m_thumbnails;
    QListWidget* m_list;
    QPushButton* m_load;
    QLabel* m_status;
    PresetThumbnails* m_renderer;
    std::optional<core::TransferFunction> m_applied;  // of the highlighted preset
    quint64 m_thumbnailVolume = 0;  // the document's volumeVersion the thumbnails show
};

}  // namespace voxscope::ui
