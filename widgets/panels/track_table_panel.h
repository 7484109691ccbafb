#pragma once

#include "core/tracks/track_set.h"

#include <QWidget>

class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace swarmtrack {

class Document;
class TrackTableModel;

// The track table dock's content: a filter box over a sortable table whose
// selection follows the Document's; tracks the filter hides stay selected.
// A click on a track present at the current frame asks every view to frame
// it; double-click also jumps to the track's first frame.
class TrackTablePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TrackTablePanel(Document* document, QWidget* parent = nullptr);

  QTableView* tableView() const { return table_; }
  QLineEdit* filterEdit() const { return filter_; }
  TrackTableModel* model() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }

 private:
  void selectionFromDocument();
  void selectionToDocument();
  void setFilter(const QString& text);
  // The track's row passes the filter.
  bool isShown(TrackId id) const;
  void showRow(const class QModelIndex& index);
  void activateRow(const class QModelIndex& index);

  Document* document_;
  TrackTableModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLineEdit* filter_;
  bool syncing_ = false;
};

}  // namespace swarmtrack
