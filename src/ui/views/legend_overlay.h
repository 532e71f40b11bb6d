#pragma once

#include <QImage>
#include <QWidget>

namespace voxscope::ui {

class SceneDocument;

/// The transfer function's colour legend (core::drawColourLegend: a bar of its colours with its
/// opacity beside it and values in data units) drawn over a view, letting the mouse through.
/// Hidden until View > Colour legend shows it.
class LegendOverlay final : public QWidget {
    Q_OBJECT
public:
    LegendOverlay(const SceneDocument& document, QWidget* parent);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    const SceneDocument& m_document;
    // The legend drawn at this size for this function: made again only when either changes.
    QImage m_legend;
    quint64 m_legendVersion = 0;
};

}  // namespace voxscope::ui
