#include "widgets/panels/track_table_panel.h"

#include "widgets/document/document.h"
#include "widgets/panels/track_table_model.h"

#include <QHeaderView>
#include <QItemSelection>
#include <QLineEdit>
#include <QScopedValueRollback>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

namespace swarmtrack {

TrackTablePanel::TrackTablePanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  model_ = new TrackTableModel(document_, this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(TrackTableModel::kSortRole);
  proxy_->setFilterKeyColumn(-1);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);

  filter_ = new QLineEdit(this);
  filter_->setObjectName("TrackFilter");
  filter_->setPlaceholderText(tr("Filter by id, label or flags"));
  filter_->setClearButtonEnabled(true);
  filter_->setToolTip(
      tr("Shows only the tracks whose id, label or flags contain the text. Selected tracks stay "
         "selected while the filter hides them, so tracks found one after another can be "
         "merged or swapped."));
  connect(filter_, &QLineEdit::textChanged, this, &TrackTablePanel::setFilter);

  table_ = new QTableView(this);
  table_->setObjectName("TrackTable");
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(TrackTableModel::kId, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  layout->addWidget(filter_);
  layout->addWidget(table_);

  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &TrackTablePanel::selectionToDocument);
  connect(document_, &Document::selectionChanged, this, &TrackTablePanel::selectionFromDocument);
  // A reset drops the view's selection; restore the document's.
  connect(model_, &QAbstractItemModel::modelReset, this, &TrackTablePanel::selectionFromDocument);
  connect(table_, &QAbstractItemView::doubleClicked, this, &TrackTablePanel::activateRow);
  connect(table_, &QAbstractItemView::clicked, this, &TrackTablePanel::showRow);
}

void TrackTablePanel::setFilter(const QString& text) {
  {
    // Rows the filter hides leave the view's selection, not the Document's.
    QScopedValueRollback<bool> guard(syncing_, true);
    proxy_->setFilterFixedString(text);
  }
  selectionFromDocument();  // the selected rows still shown, scrolled to
}

void TrackTablePanel::selectionToDocument() {
  if (syncing_) return;
  QSet<TrackId> ids;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows()) {
    ids.insert(index.data(TrackTableModel::kTrackIdRole).toLongLong());
  }
  // A click changes the rows it can see; selected tracks the filter hides stay.
  for (TrackId id : document_->selection()) {
    if (!isShown(id)) ids.insert(id);
  }
  QScopedValueRollback<bool> guard(syncing_, true);
  document_->setSelection(ids);
}

void TrackTablePanel::selectionFromDocument() {
  if (syncing_) return;
  QScopedValueRollback<bool> guard(syncing_, true);
  QItemSelection selection;
  for (TrackId id : document_->selection()) {
    const int row = model_->rowOf(id);
    if (row < 0) continue;
    const QModelIndex index = proxy_->mapFromSource(model_->index(row, 0));
    if (index.isValid()) selection.select(index, index);
  }
  table_->selectionModel()->select(selection,
                                   QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  if (!selection.isEmpty()) table_->scrollTo(selection.indexes().first());
}

bool TrackTablePanel::isShown(TrackId id) const {
  const int row = model_->rowOf(id);
  return row >= 0 && proxy_->mapFromSource(model_->index(row, 0)).isValid();
}

void TrackTablePanel::showRow(const QModelIndex& index) {
  // One click on a track present at this frame brings it into every view.
  if (!index.isValid() || document_->selection().size() != 1) return;
  const TrackId id = index.data(TrackTableModel::kTrackIdRole).toLongLong();
  const Track* track = document_->tracks().Find(id);
  if (track && document_->isSelected(id) && track->At(document_->currentFrame())) {
    document_->requestFocus({id});
  }
}

void TrackTablePanel::activateRow(const QModelIndex& index) {
  if (!index.isValid()) return;
  const TrackId id = index.data(TrackTableModel::kTrackIdRole).toLongLong();
  const Track* track = document_->tracks().Find(id);
  if (!track || track->empty()) return;
  document_->setSelection({id});
  document_->setCurrentFrame(track->FirstFrame());
  document_->requestFocus({id});
}

}  // namespace swarmtrack
