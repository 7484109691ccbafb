#pragma once

#include "core/tracks/review_queue.h"
#include "core/tracks/track_set.h"

#include <QAbstractTableModel>
#include <QString>

#include <unordered_set>
#include <vector>

namespace swarmtrack {

// A track counts as verified when it has points and every one is flagged
// verified (VerifyTrackAction marks them all).
bool IsTrackVerified(const Track& track);

// Translated name of a review kind, for the GUI.
QString ReviewKindText(ReviewKind kind);
// The item's reason in translated words, with its units and plurals (the
// core's ReviewItem::description says the same in English).
QString ReviewReasonText(const ReviewItem& item);

// The review queue as a table, rows in rank order. An item is reviewed when
// every track it involves is verified; reviewed rows are greyed out.
class ReviewQueueModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kKind, kFrame, kTracks, kScore, kReason, kColumnCount };
  enum Role {
    kRankRole = Qt::UserRole + 1,  // int: the item's row here (its rank)
    kSortRole,                     // numeric or text value for sorting
    kReviewedRole,                 // bool
  };

  explicit ReviewQueueModel(QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  // Replaces the queue (a reset).
  void setItems(std::vector<ReviewItem> items, const std::unordered_set<TrackId>& verified);
  // Updates the reviewed marks after verifications changed.
  void setVerified(const std::unordered_set<TrackId>& verified);

  const std::vector<ReviewItem>& items() const { return items_; }
  const ReviewItem& item(int rank) const { return items_[rank]; }
  bool isReviewed(int rank) const { return reviewed_[rank] != 0; }
  int reviewedCount() const { return reviewed_count_; }
  // The rank of an item with the same kind, frame and tracks, or -1.
  int rankOf(const ReviewItem& item) const;

 private:
  void markReviewed(const std::unordered_set<TrackId>& verified);

  std::vector<ReviewItem> items_;
  std::vector<char> reviewed_;
  int reviewed_count_ = 0;
};

}  // namespace swarmtrack
