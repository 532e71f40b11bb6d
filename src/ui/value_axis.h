#pragma once

#include <QWidget>
#include <optional>

namespace voxscope::ui {

class SceneDocument;

/// The value of transfer-function entry `entry` (0..255) of the volume shown, in its data
/// units (contracts section 5: after the file's rescale, Hounsfield units for CT); none
/// without a volume.
std::optional<double> entryDataValue(const SceneDocument& document, int entry);

/// Under the transfer-function editor, as wide: labelled ticks at round values of the data
/// units across the function's range, entry 0 under the editor's left edge and 255 under its
/// right. Empty without a volume.
class ValueAxis final : public QWidget {
    Q_OBJECT
public:
    explicit ValueAxis(const SceneDocument& document, QWidget* parent = nullptr);
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }
    /// The tick values drawn (for tests).
    std::vector<double> ticks() const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    const SceneDocument& m_document;
};

}  // namespace voxscope::ui
