#include "ui/transfer/preset_gallery.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/base/input_error.h"
#include "ui/document/scene_document.h"
#include "ui/transfer/preset_thumbnails.h"

namespace voxscope::ui {

namespace {

// Until its thumbnail arrives an item shows this grey square, the size the thumbnail will be.
QPixmap placeholder() {
    QPixmap pixmap(PresetThumbnails::kSize, PresetThumbnails::kSize);
    pixmap.fill(QColor(60, 60, 60));
    return pixmap;
}

}  // namespace

void applyLook(SceneDocument& document, const PresetLook& look, const QString& text) {
    const core::RenderSettings settings = withLook(document.renderSettings(), look);
    // A preset is made for the volume's default range: a range set by hand goes with it.
    const TransferState state{look.function, std::nullopt, {}};  // a preset starts clean
    const bool functionChanges = state != document.transferState();
    const bool settingsChange = settings != document.renderSettings();
    // A macro only for two changes: an empty one would still be an undo step of its own.
    if (functionChanges && settingsChange) {
        document.undoStack().beginMacro(text);
    }
    document.setTransferState(state, text);
    document.setRenderSettings(settings);
    if (functionChanges && settingsChange) {
        document.undoStack().endMacro();
    }
}

PresetGallery::PresetGallery(SceneDocument& document, QWidget* parent)
    : QDialog(parent),
      m_document(document),
      m_presets(builtInPresets()),
      m_list(new QListWidget),
      m_load(new QPushButton(tr("Load Slicer presets.xml..."))),
      m_status(new QLabel),
      m_renderer(new PresetThumbnails(this)) {
    setWindowTitle(tr("Transfer-function presets"));
    setObjectName("presetGallery");
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(PresetThumbnails::kSize, PresetThumbnails::kSize));
    m_list->setGridSize(QSize(PresetThumbnails::kSize + 36, PresetThumbnails::kSize + 40));
    m_list->setMovement(QListView::Static);
    m_list->setResizeMode(QListView::Adjust);
    m_list->setWordWrap(true);
    m_list->setMinimumSize(4 * (PresetThumbnails::kSize + 36) + 24,
                           2 * (PresetThumbnails::kSize + 40) + 12);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addButton(m_load, QDialogButtonBox::ActionRole);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_list);
    layout->addWidget(m_status);
    layout->addWidget(buttons);
    addItems(0);

    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    connect(m_list, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { choose(m_list->row(item)); });
    connect(m_load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Load 3D Slicer presets"), {}, tr("Slicer presets (*.xml);;All files (*)"));
        if (!path.isEmpty()) {
            loadPresetFile(path);
        }
    });
    connect(m_renderer, &PresetThumbnails::thumbnailReady, this, &PresetGallery::showThumbnail);
    connect(m_renderer, &PresetThumbnails::finished, this, [this](double ms) {
        m_status->setText(tr("%1 thumbnails of this volume in %2 ms (fast CPU renderer, 1 thread)")
                              .arg(m_presets.size())
                              .arg(ms, 0, 'f', 0));
    });
    // The highlighted preset is the one the function is: an edit or an undo away from it
    // clears the highlight.
    connect(&m_document, &SceneDocument::transferFunctionChanged, this, [this] {
        if (m_applied && *m_applied != m_document.transferFunction()) {
            m_applied.reset();
            m_list->clearSelection();
        }
    });
    connect(&m_document, &SceneDocument::volumeChanged, this, [this] {
        if (isVisible()) {
            renderThumbnails();
        }
    });
}

PresetGallery::~PresetGallery() = default;

void PresetGallery::addItems(std::size_t first) {
    for (std::size_t i = first; i < m_presets.size(); ++i) {
        auto* item = new QListWidgetItem(QIcon(placeholder()), m_presets[i].name);
        item->setToolTip(tr("%1 (%2)").arg(m_presets[i].name, m_presets[i].origin));
        m_list->addItem(item);
        m_thumbnails.emplace_back();
    }
}

int PresetGallery::indexOf(const QString& name) const {
    for (std::size_t i = 0; i < m_presets.size(); ++i) {
        if (m_presets[i].name == name) {
            return int(i);
        }
    }
    return -1;
}

void PresetGallery::showEvent(QShowEvent* event) {
    QDialog::showEvent(event);
    if (m_thumbnailVolume != m_document.volumeVersion()) {
        renderThumbnails();
    }
}

void PresetGallery::renderThumbnails() {
    m_thumbnailVolume = m_document.volumeVersion();
    const LoadedVolume& loaded = m_document.loadedVolume();
    for (std::size_t i = 0; i < m_presets.size(); ++i) {
        m_thumbnails[i] = QImage();
        m_list->item(int(i))->setIcon(QIcon(placeholder()));
    }
    if (!loaded.volume) {
        m_status->setText(tr("Open a volume to see the presets on it and apply them."));
        m_renderer->render(loaded, {}, m_document.renderSettings());  // stops a render running
        return;
    }
    std::vector<PresetLook> looks;
    for (const TransferPreset& preset : m_presets) {
        looks.push_back(presetLook(preset, *loaded.volume, &loaded.histogram));
    }
    m_status->setText(tr("Rendering thumbnails of this volume..."));
    m_renderer->render(loaded, std::move(looks), m_document.renderSettings());
}

void PresetGallery::showThumbnail(int index, const QImage& image) {
    m_thumbnails[std::size_t(index)] = image;
    m_list->item(index)->setIcon(QIcon(QPixmap::fromImage(image)));
}

void PresetGallery::choose(int index) {
    const LoadedVolume& loaded = m_document.loadedVolume();
    if (index < 0 || index >= presetCount() || !loaded.volume) {
        return;
    }
    const TransferPreset& chosen = m_presets[std::size_t(index)];
    const PresetLook look = presetLook(chosen, *loaded.volume, &loaded.histogram);
    m_applied = look.function;
    applyLook(m_document, look, tr("Apply preset %1").arg(chosen.name));
    m_list->setCurrentRow(index);
}

bool PresetGallery::loadPresetFile(const QString& path) {
    std::vector<TransferPreset> loaded;
    try {
        loaded = readPresetFile(path);
    } catch (const core::InputError& e) {
        QMessageBox::warning(this, tr("Cannot load presets"), QString::fromStdString(e.what()));
        return false;
    }
    const std::size_t first = m_presets.size();
    for (TransferPreset& preset : loaded) {
        m_presets.push_back(std::move(preset));
    }
    addItems(first);
    renderThumbnails();
    return true;
}

}  // namespace voxscope::ui
