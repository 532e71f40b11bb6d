#pragma once

#include <QWidget>
#include <optional>

namespace voxscope::ui {

class SceneDocument;
class TransferFunctionEditor;

/// The value at continuous entry position `entry` (0..255) of the transfer function's range,
/// in the volume's data units (contracts section 5: after the file's rescale, Hounsfield units
/// for CT); none without a volume.
std::optional<double> entryDataValue(const SceneDocument& document, double entry);

/// Under the transfer-function editor, as wide: labelled ticks at round values of the data
/// units across the entries in the editor's view, its first under the editor's left edge and
/// its last under its right (the whole range unzoomed). Empty without a volume.
class ValueAxis final : public QWidget {
    Q_OBJECT
public:
    ValueAxis(const SceneDocument& document, const TransferFunctionEditor& editor,
              QWidget* parent = nullptr);
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }
    /// The tick values drawn (for tests).
    std::vector<double> ticks() const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    /// The data values at the editor's left and right edges.
    std::optional<std::pair<double, double>> shownRange() const;
    const SceneDocument& m_document;
    const TransferFunctionEditor& m_editor;
};

}  // namespace voxscope::ui
