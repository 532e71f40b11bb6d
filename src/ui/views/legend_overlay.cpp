#include "ui/views/legend_overlay.h"

#include <QPainter>

#include "core/transfer/colour_legend.h"
#include "ui/document/scene_document.h"

namespace voxscope::ui {

LegendOverlay::LegendOverlay(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    hide();
    connect(&document, &SceneDocument::transferFunctionChanged, this,
            qOverload<>(&QWidget::update));
    connect(&document, &SceneDocument::volumeChanged, this, qOverload<>(&QWidget::update));
}

void LegendOverlay::paintEvent(QPaintEvent*) {
    const LoadedVolume& loaded = m_document.loadedVolume();
    if (!loaded.volume) {
        return;
    }
    const quint64 version = m_document.transferVersion() ^ (m_document.volumeVersion() << 32);
    if (m_legend.size() != size() || m_legendVersion != version) {
        // Drawn by the same code as `voxscope render --legend`, on a clear picture.
        core::Image image(width(), height(), glm::vec4(0.0f));
        core::drawColourLegend(image, m_document.transferFunction(), m_document.transferRange(),
                               core::unitName(*loaded.volume));
        m_legend = QImage(width(), height(), QImage::Format_RGBA8888);
        for (int row = 0; row < height(); ++row) {
            uchar* line = m_legend.scanLine(row);
            for (int column = 0; column < width(); ++column) {
                const glm::vec4 pixel = image.at(column, row);
                for (int c = 0; c < 4; ++c) {
                    line[4 * column + c] = uchar(core::toByte(pixel[c]));
                }
            }
        }
        m_legendVersion = version;
    }
    QPainter(this).drawImage(0, 0, m_legend);
}

}  // namespace voxscope::ui
