#pragma once

#include <QComboBox>
#include <cstddef>

namespace voxscope::ui {

class SceneDocument;

/// A 2D view's choice in its corner: the scene, or a slice of the volume (axial, coronal,
/// sagittal, or an i, j, k voxel plane). It edits the document's slice state for its view and
/// follows it.
class SliceSelector final : public QComboBox {
    Q_OBJECT
public:
    /// `view`: which 2D view's choice (0 top, 1 front, 2 side).
    SliceSelector(SceneDocument& document, std::size_t view, QWidget* parent);

signals:
    /// A person chose a plane (not the scene) here.
    void planeChosen();

private:
    void choose(int item);
    void showChoice();

    SceneDocument& m_document;
    std::size_t m_view;
};

}  // namespace voxscope::ui
