#include "ui/loading/series_chooser.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace voxscope::ui {

SeriesChooser::SeriesChooser(const QString& folder, const std::vector<core::SeriesSummary>& series,
                             QWidget* parent)
    : QDialog(parent), m_series(series), m_list(new QTreeWidget) {
    setWindowTitle(tr("Choose a series"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("%1 holds %2 series. Open which one?")
                                     .arg(QFileInfo(folder).fileName())
                                     .arg(series.size())));
    m_list->setHeaderLabels(
        {tr("Description"), tr("Modality"), tr("Images"), tr("Size"), tr("Orientation")});
    m_list->setRootIsDecorated(false);
    m_list->setAllColumnsShowFocus(true);
    for (const core::SeriesSummary& summary : series) {
        const QString description = summary.description.empty()
                                        ? tr("(no description)")
                                        : QString::fromStdString(summary.description);
        auto* item = new QTreeWidgetItem({description, QString::fromStdString(summary.modality),
                                          QString::number(summary.images),
                                          tr("%1 x %2").arg(summary.columns).arg(summary.rows),
                                          QString::fromStdString(summary.orientation)});
        item->setToolTip(0, QString::fromStdString(summary.selector()));
        m_list->addTopLevelItem(item);
    }
    m_list->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_list->setCurrentItem(m_list->topLevelItem(0));
    layout->addWidget(m_list);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_list, &QTreeWidget::itemDoubleClicked, this, &QDialog::accept);
    resize(560, 300);
}

const core::SeriesSummary& SeriesChooser::chosen() const {
    const int row = std::max(0, m_list->indexOfTopLevelItem(m_list->currentItem()));
    return m_series[std::size_t(row)];
}

}  // namespace voxscope::ui
