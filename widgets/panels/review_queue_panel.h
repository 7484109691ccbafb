#pragma once

#include "core/tracks/review_queue.h"
#include "core/tracks/track_set.h"

#include <QElapsedTimer>
#include <QSet>
#include <QWidget>

#include <memory>
#include <unordered_set>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QModelIndex;
class QProgressBar;
class QSortFilterProxyModel;
class QSpinBox;
class QTableView;
class QToolButton;
class QWidget;

namespace swarmtrack {

class BackgroundRecompute;
class Document;
class ReviewQueueModel;

// The review dock's content: the ranked queue of suspicious places
// (BuildReviewQueue), rebuilt in a worker thread shortly after each edit;
// the proofreading progress (verified tracks, places left); and the queue's
// thresholds. Activating an item, next() or previous() jumps there: the
// current frame becomes the item's, its tracks are selected and every view
// frames them.
class ReviewQueuePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ReviewQueuePanel(Document* document, QWidget* parent = nullptr);

  QTableView* tableView() const { return table_; }
  ReviewQueueModel* model() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  QLabel* progressLabel() const { return progress_label_; }
  QLabel* statusLabel() const { return status_label_; }
  QLabel* problemsLabel() const { return problems_label_; }

  const ReviewOptions& options() const { return options_; }
  // Validates the options: when valid they replace the current ones and the
  // queue is rebuilt; otherwise the problems are shown and nothing changes.
  // Returns the problems (empty = accepted).
  std::vector<std::string> setOptions(const ReviewOptions& options);

  // True while the queue is scheduled or being rebuilt.
  bool isBuilding() const;
  int verifiedTrackCount() const { return static_cast<int>(verified_.size()); }
  // Items whose tracks are not all verified.
  int remainingCount() const;

 public slots:
  // Jumps to the next (previous) item in the list as shown that is not yet
  // reviewed, wrapping around; false when there is none.
  bool next();
  bool previous();
  // Jumps to the item of a row of the view.
  void jumpTo(const QModelIndex& index);
  // Rebuilds now (or as soon as a stale build has stopped).
  void rebuild();

 signals:
  // A fresh queue is shown.
  void queueBuilt(int items);

 private:
  QWidget* createOptionsBox();
  void optionsFromEditors();
  void optionsToEditors();
  void recountVerified();
  void updateVerified(const QSet<TrackId>& ids);
  void updateProgress();
  void buildFinished();
  bool step(int direction);

  Document* document_;
  ReviewOptions options_;
  ReviewQueueModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLabel* progress_label_;
  QProgressBar* progress_bar_;
  QLabel* status_label_;
  QLabel* problems_label_;
  QToolButton* options_button_;
  QWidget* options_box_ = nullptr;
  QComboBox* kinetic_model_ = nullptr;
  QDoubleSpinBox* eps_k_ = nullptr;
  QDoubleSpinBox* eps_k_px_ = nullptr;
  QDoubleSpinBox* close_distance_ = nullptr;
  QDoubleSpinBox* close_distance_px_ = nullptr;
  QDoubleSpinBox* link_distance_ = nullptr;
  QDoubleSpinBox* max_reprojection_px_ = nullptr;
  QDoubleSpinBox* border_margin_px_ = nullptr;
  QDoubleSpinBox* volume_margin_ = nullptr;
  QSpinBox* min_track_length_ = nullptr;
  BackgroundRecompute* recompute_;
  std::shared_ptr<std::vector<ReviewItem>> pending_;  // filled by the running build
  QElapsedTimer build_timer_;
  std::unordered_set<TrackId> verified_;
  int resume_row_ = 0;  // where next() goes when the view has no current item
  bool editing_options_ = false;
};

}  // namespace swarmtrack
