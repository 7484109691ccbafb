#include "widgets/panels/review_queue_model.h"

#include <QGuiApplication>
#include <QPalette>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace swarmtrack {

bool IsTrackVerified(const Track& track) {
  return !track.empty() &&
         std::all_of(track.points.begin(), track.points.end(),
                     [](const TrackPoint& point) { return point.HasFlag(kFlagVerified); });
}

QString ReviewKindText(ReviewKind kind) {
  switch (kind) {
    case ReviewKind::kTrackStart:
      return ReviewQueueModel::tr("Start");
    case ReviewKind::kTrackEnd:
      return ReviewQueueModel::tr("End");
    case ReviewKind::kKineticOutlier:
      return ReviewQueueModel::tr("Jump");
    case ReviewKind::kReprojectionError:
      return ReviewQueueModel::tr("Reprojection");
    case ReviewKind::kCloseApproach:
      return ReviewQueueModel::tr("Close approach");
    case ReviewKind::kShortTrack:
      return ReviewQueueModel::tr("Short track");
    case ReviewKind::kBrokenTrack:
      return ReviewQueueModel::tr("Broken track");
  }
  return {};
}

QString ReviewReasonText(const ReviewItem& item) {
  if (item.track_ids.empty()) return QString::fromStdString(item.description);
  const QString value =
      (item.unit.empty()           ? QString::number(item.value, 'g', 3)
       : std::abs(item.value) < 10 ? QString::number(item.value, 'f', 1)
                                   : QString::number(item.value, 'f', 0)) +
      (item.unit.empty() ? QString() : QString(" ") + QString::fromStdString(item.unit));
  const TrackId first = item.track_ids.front();
  switch (item.kind) {
    case ReviewKind::kTrackStart:
      return item.unit == "px" ? ReviewQueueModel::tr(
                                     "track %1 starts at frame %2, %3 from the image border, "
                                     "with no track ending just before")
                                     .arg(first)
                                     .arg(item.frame)
                                     .arg(value)
                               : ReviewQueueModel::tr(
                                     "track %1 starts at frame %2, %3 inside the volume, "
                                     "with no track ending just before")
                                     .arg(first)
                                     .arg(item.frame)
                                     .arg(value);
    case ReviewKind::kTrackEnd:
      return item.unit == "px" ? ReviewQueueModel::tr(
                                     "track %1 ends at frame %2, %3 from the image border, "
                                     "with no track starting just after")
                                     .arg(first)
                                     .arg(item.frame)
                                     .arg(value)
                               : ReviewQueueModel::tr(
                                     "track %1 ends at frame %2, %3 inside the volume, "
                                     "with no track starting just after")
                                     .arg(first)
                                     .arg(item.frame)
                                     .arg(value);
    case ReviewKind::kKineticOutlier:
      return ReviewQueueModel::tr("track %1 jumps %2 at frame %3 (%4 times the jump limit)")
          .arg(first)
          .arg(value)
          .arg(item.frame)
          .arg(item.measure, 0, 'f', 1);
    case ReviewKind::kReprojectionError:
      return ReviewQueueModel::tr("track %1 reprojects %2 from its image positions at frame %3")
          .arg(first)
          .arg(value)
          .arg(item.frame);
    case ReviewKind::kCloseApproach:
      if (item.track_ids.size() < 2) break;
      return ReviewQueueModel::tr("tracks %1 and %2 come within %3 at frame %4")
          .arg(item.track_ids[0])
          .arg(item.track_ids[1])
          .arg(value)
          .arg(item.frame);
    case ReviewKind::kShortTrack:
      return ReviewQueueModel::tr("track %1 has only %n point(s)", nullptr,
                                  static_cast<int>(item.value))
          .arg(first);
    case ReviewKind::kBrokenTrack: {
      const int gap = item.last_frame - item.frame;
      const QString ends =
          ReviewQueueModel::tr("track %1 ends at frame %2").arg(item.ended).arg(item.frame);
      QString starts;
      if (gap == 0) {
        starts = ReviewQueueModel::tr("track %1 starts in the same frame %2 away")
                     .arg(item.started)
                     .arg(value);
      } else if (gap > 0) {
        starts = ReviewQueueModel::tr("track %1 starts %n frame(s) later %2 away", nullptr, gap)
                     .arg(item.started)
                     .arg(value);
      } else {
        starts = ReviewQueueModel::tr("track %1 starts %n frame(s) earlier %2 away", nullptr, -gap)
                     .arg(item.started)
                     .arg(value);
      }
      return ReviewQueueModel::tr("%1; %2").arg(ends, starts);
    }
  }
  return QString::fromStdString(item.description);
}

ReviewQueueModel::ReviewQueueModel(QObject* parent) : QAbstractTableModel(parent) {}

int ReviewQueueModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(items_.size());
}

int ReviewQueueModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant ReviewQueueModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const int rank = index.row();
  const ReviewItem& item = items_[rank];
  const bool reviewed = isReviewed(rank);
  switch (role) {
    case kRankRole:
      return rank;
    case kReviewedRole:
      return reviewed;
    case Qt::DisplayRole:
    case kSortRole:
      switch (index.column()) {
        case kKind:
          if (role == kSortRole) return static_cast<int>(item.kind);
          return reviewed ? tr("\u2713 %1").arg(ReviewKindText(item.kind))
                          : ReviewKindText(item.kind);
        case kFrame:
          return item.frame;
        case kTracks: {
          if (role == kSortRole) {
            return QVariant::fromValue<qlonglong>(item.track_ids.empty() ? -1
                                                                         : item.track_ids.front());
          }
          QStringList ids;
          for (TrackId id : item.track_ids) ids << QString::number(id);
          return ids.join(", ");
        }
        case kScore:
          if (role == kSortRole) return item.score;
          return tr("%1 %").arg(item.score * 100, 0, 'f', 0);
        case kReason:
          return ReviewReasonText(item);
      }
      return {};
    case Qt::TextAlignmentRole:
      if (index.column() == kFrame || index.column() == kScore) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
      }
      return {};
    case Qt::ForegroundRole:
      if (reviewed) return QGuiApplication::palette().color(QPalette::Disabled, QPalette::Text);
      return {};
    case Qt::ToolTipRole:
      // The whole reason, however narrow its column.
      return reviewed
                 ? tr("%1\nReviewed: every track involved is verified.").arg(ReviewReasonText(item))
                 : ReviewReasonText(item);
  }
  return {};
}

QVariant ReviewQueueModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case kKind:
        return tr("Kind");
      case kFrame:
        return tr("Frame");
      case kTracks:
        return tr("Tracks");
      case kScore:
        return tr("Score");
      case kReason:
        return tr("Reason");
    }
  }
  if (role == Qt::ToolTipRole && section == kScore) {
    return tr(
        "The estimated chance that this place holds a tracking error: the share of such "
        "places that were errors on simulated recordings with a known truth. The queue's "
        "rank.");
  }
  return {};
}

void ReviewQueueModel::setItems(std::vector<ReviewItem> items,
                                const std::unordered_set<TrackId>& verified) {
  beginResetModel();
  items_ = std::move(items);
  markReviewed(verified);
  endResetModel();
}

void ReviewQueueModel::setVerified(const std::unordered_set<TrackId>& verified) {
  const std::vector<char> before = reviewed_;
  markReviewed(verified);
  for (size_t rank = 0; rank < items_.size(); ++rank) {
    if (before[rank] == reviewed_[rank]) continue;
    const int row = static_cast<int>(rank);
    emit dataChanged(index(row, 0), index(row, kColumnCount - 1));
  }
}

int ReviewQueueModel::rankOf(const ReviewItem& item) const {
  for (size_t rank = 0; rank < items_.size(); ++rank) {
    const ReviewItem& other = items_[rank];
    if (other.kind == item.kind && other.frame == item.frame && other.track_ids == item.track_ids) {
      return static_cast<int>(rank);
    }
  }
  return -1;
}

void ReviewQueueModel::markReviewed(const std::unordered_set<TrackId>& verified) {
  reviewed_.assign(items_.size(), 0);
  reviewed_count_ = 0;
  for (size_t rank = 0; rank < items_.size(); ++rank) {
    const std::vector<TrackId>& ids = items_[rank].track_ids;
    const bool all = !ids.empty() && std::all_of(ids.begin(), ids.end(), [&](TrackId id) {
      return verified.count(id) > 0;
    });
    reviewed_[rank] = all;
    reviewed_count_ += all;
  }
}

}  // namespace swarmtrack
