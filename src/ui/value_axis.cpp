#include "ui/value_axis.h"

#include <QPainter>
#include <cmath>

#include "core/base/axis_ticks.h"
#include "ui/scene_document.h"
#include "ui/transfer_function_editor.h"

namespace voxscope::ui {

namespace {

constexpr int kMaxTicks = 6;
constexpr int kTickPixels = 4;

}  // namespace

std::optional<double> entryDataValue(const SceneDocument& document, int entry) {
    const LoadedVolume& loaded = document.loadedVolume();
    if (!loaded.volume) {
        return std::nullopt;
    }
    const core::ValueDomain domain = loaded.histogram.domain;
    const double stored =
        domain.low + (domain.high - domain.low) * double(entry) / (core::kTransferEntryCount - 1);
    return loaded.volume->units().value(stored);
}

ValueAxis::ValueAxis(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    connect(&document, &SceneDocument::volumeChanged, this, qOverload<>(&QWidget::update));
}

QSize ValueAxis::sizeHint() const {
    return {TransferFunctionEditor::kSize + 40, fontMetrics().height() + kTickPixels + 2};
}

std::vector<double> ValueAxis::ticks() const {
    const std::optional<double> low = entryDataValue(m_document, 0);
    const std::optional<double> high = entryDataValue(m_document, core::kTransferEntryCount - 1);
    return low && high ? core::axisTicks(*low, *high, kMaxTicks) : std::vector<double>{};
}

void ValueAxis::paintEvent(QPaintEvent*) {
    const std::optional<double> low = entryDataValue(m_document, 0);
    const std::optional<double> high = entryDataValue(m_document, core::kTransferEntryCount - 1);
    if (!low || !high || !(*high > *low)) {
        return;
    }
    QPainter painter(this);
    painter.setPen(palette().color(QPalette::WindowText));
    // The editor is centred in the panel, as this axis is: entry e sits at left + e.
    const double left = (width() - TransferFunctionEditor::kSize) / 2.0;
    const double pixelsPerValue = (TransferFunctionEditor::kSize - 1) / (*high - *low);
    for (double value : core::axisTicks(*low, *high, kMaxTicks)) {
        const double x = left + 0.5 + (value - *low) * pixelsPerValue;
        painter.drawLine(QPointF(x, 0), QPointF(x, kTickPixels));
        const QString text = QString::number(value, 'g', 6);
        const int textWidth = fontMetrics().horizontalAdvance(text);
        painter.drawText(QPointF(x - textWidth / 2.0, kTickPixels + fontMetrics().ascent()), text);
    }
}

}  // namespace voxscope::ui
