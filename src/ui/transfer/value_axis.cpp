#include "ui/transfer/value_axis.h"

#include <QPainter>
#include <cmath>

#include "core/base/axis_ticks.h"
#include "ui/document/scene_document.h"
#include "ui/transfer/transfer_function_editor.h"

namespace voxscope::ui {

namespace {

constexpr int kMaxTicks = 6;
constexpr int kTickPixels = 4;

}  // namespace

std::optional<double> entryDataValue(const SceneDocument& document, double entry) {
    if (!document.loadedVolume().volume) {
        return std::nullopt;
    }
    const core::DataRange range = document.transferRange();
    return range.low + (range.high - range.low) * entry / (core::kTransferEntryCount - 1);
}

ValueAxis::ValueAxis(const SceneDocument& document, const TransferFunctionEditor& editor,
                     QWidget* parent)
    : QWidget(parent), m_document(document), m_editor(editor) {
    connect(&document, &SceneDocument::volumeChanged, this, qOverload<>(&QWidget::update));
    connect(&document, &SceneDocument::transferFunctionChanged, this,
            qOverload<>(&QWidget::update));
    connect(&editor, &TransferFunctionEditor::viewChanged, this, qOverload<>(&QWidget::update));
}

std::optional<std::pair<double, double>> ValueAxis::shownRange() const {
    const std::optional<double> low = entryDataValue(m_document, m_editor.viewStart());
    const std::optional<double> high = entryDataValue(m_document, m_editor.viewEnd());
    if (!low || !high || !(*high > *low)) {
        return std::nullopt;
    }
    return std::pair{*low, *high};
}

QSize ValueAxis::sizeHint() const {
    return {TransferFunctionEditor::kSize + 40, fontMetrics().height() + kTickPixels + 2};
}

std::vector<double> ValueAxis::ticks() const {
    const auto range = shownRange();
    return range ? core::axisTicks(range->first, range->second, kMaxTicks) : std::vector<double>{};
}

void ValueAxis::paintEvent(QPaintEvent*) {
    const auto range = shownRange();
    if (!range) {
        return;
    }
    const auto [low, high] = *range;
    QPainter painter(this);
    painter.setPen(palette().color(QPalette::WindowText));
    // The editor is centred in the panel, as this axis is: entry e sits at left + e.
    const double left = (width() - TransferFunctionEditor::kSize) / 2.0;
    const double pixelsPerValue = (TransferFunctionEditor::kSize - 1) / (high - low);
    for (double value : core::axisTicks(low, high, kMaxTicks)) {
        const double x = left + 0.5 + (value - low) * pixelsPerValue;
        painter.drawLine(QPointF(x, 0), QPointF(x, kTickPixels));
        const QString text = QString::number(value, 'g', 6);
        const int textWidth = fontMetrics().horizontalAdvance(text);
        painter.drawText(QPointF(x - textWidth / 2.0, kTickPixels + fontMetrics().ascent()), text);
    }
}

}  // namespace voxscope::ui
