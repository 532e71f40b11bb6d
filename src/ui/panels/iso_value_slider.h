#pragma once

#include <QWidget>

#include "core/volume/histogram.h"

namespace voxscope::ui {

/// The iso value over the volume's histogram: a bar per bin, log(1 + count) high (a CT's air
/// would flatten everything else), across the transfer function's domain in data units, and a
/// line at the iso value. A click or a drag sets the value; the panel beside it holds a spin
/// box for the exact number.
class IsoValueSlider : public QWidget {
    Q_OBJECT

public:
    explicit IsoValueSlider(QWidget* parent = nullptr);

    /// The histogram, and the data values of its first and last bin centres.
    void setHistogram(const core::Histogram& histogram, double low, double high);
    /// Moves the line without a signal (the settings changed elsewhere).
    void setValue(double value);
    double value() const { return m_value; }
    const core::Histogram& histogram() const { return m_histogram; }
    double low() const { return m_low; }
    double high() const { return m_high; }
    /// The data value under widget column x (clamped to the range), and the column of a value.
    double valueAt(int x) const;
    int columnOf(double value) const;

    QSize sizeHint() const override { return {256, 36}; }
    QSize minimumSizeHint() const override { return {64, 24}; }

signals:
    /// The mouse moved the line; `pressed` for the press that starts a drag, so that the
    /// panel can make the press and its drag one undo step.
    void valueDragged(double value, bool pressed);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    void drag(int x, bool pressed);

    core::Histogram m_histogram;
    double m_low = 0.0;
    double m_high = 255.0;
    double m_value = 127.5;
};

}  // namespace voxscope::ui
