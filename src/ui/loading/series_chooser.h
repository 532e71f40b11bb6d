#pragma once

#include <QDialog>
#include <vector>

#include "core/io/medical/medical_volume.h"

class QTreeWidget;

namespace voxscope::ui {

/// The series of a DICOM folder that holds several, for the user to pick one: description,
/// modality, images and image size, most images first (and chosen).
class SeriesChooser final : public QDialog {
    Q_OBJECT
public:
    SeriesChooser(const QString& folder, const std::vector<core::SeriesSummary>& series,
                  QWidget* parent);
    /// The series chosen (the one selected when OK was pressed).
    const core::SeriesSummary& chosen() const;
    QTreeWidget* list() const { return m_list; }

private:
    std::vector<core::SeriesSummary> m_series;
    QTreeWidget* m_list;
};

}  // namespace voxscope::ui
