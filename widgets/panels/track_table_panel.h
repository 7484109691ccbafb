#pragma once

#include <QWidget>

class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace swarmtrack {

class Document;
class TrackTableModel;

// The track table dock's content: a filter box over a sortable table whose
// selection follows the Document's. Double-click jumps to the track's first
// frame and asks every view to frame it.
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
  void activateRow(const class QModelIndex& index);

  Document* document_;
  TrackTableModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLineEdit* filter_;
  bool syncing_ = false;
};

}  // namespace swarmtrack
