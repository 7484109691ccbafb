#include "widgets/panels/track_table_model.h"

#include "core/tracks/reprojection_error.h"
#include "widgets/document/document.h"
#include "widgets/document/track_style.h"

#include <QBrush>
#include <QFont>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace swarmtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// FNV-1a over what the reprojection error depends on: frames and positions.
uint64_t Fingerprint(const Track& track) {
  uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](uint64_t word) {
    hash ^= word;
    hash *= 1099511628211ull;
  };
  auto mix_double = [&mix](double value) {
    uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    mix(bits);
  };
  for (const TrackPoint& point : track.points) {
    mix(static_cast<uint64_t>(point.frame));
    for (int i = 0; i < 3; ++i) mix_double(point.position[i]);
    for (int i = 0; i < 2; ++i) {
      mix_double(point.left[i]);
      mix_double(point.right[i]);
    }
  }
  return hash;
}

QString FormatNumber(double value, int decimals) {
  return std::isnan(value) ? QString() : QString::number(value, 'f', decimals);
}

}  // namespace

TrackSummary SummarizeTrack(const Track& track, const StereoRig* rig) {
  TrackSummary summary;
  summary.id = track.id;
  summary.label = QString::fromStdString(track.label);
  summary.length = static_cast<int>(track.size());
  summary.mean_speed = kNaN;
  summary.mean_reprojection_error = kNaN;
  summary.verification = track.VerifiedPoints();
  if (track.empty()) return summary;
  summary.first_frame = track.FirstFrame();
  summary.last_frame = track.LastFrame();
  double distance = 0;
  int frames = 0;
  for (size_t i = 0; i < track.points.size(); ++i) {
    summary.flags |= track.points[i].flags;
    if (track.points[i].HasFlag(kFlagVerified)) ++summary.verified_points;
    if (i == 0) continue;
    const TrackPoint& a = track.points[i - 1];
    const TrackPoint& b = track.points[i];
    if (!a.HasPosition() || !b.HasPosition()) continue;
    distance += (b.position - a.position).norm();
    frames += b.frame - a.frame;
  }
  if (frames > 0) summary.mean_speed = distance / frames;
  if (rig) summary.mean_reprojection_error = MeanReprojectionError(track, *rig);
  return summary;
}

TrackTableModel::TrackTableModel(Document* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {
  connect(document_, &Document::tracksChanged, this, &TrackTableModel::rebuild);
  connect(document_, &Document::tracksEdited, this, &TrackTableModel::applyEdit);
  connect(document_, &Document::rigChanged, this, [this] {
    error_cache_.clear();
    rebuild();
  });
  rebuild();
}

void TrackTableModel::rebuild() {
  beginResetModel();
  summaries_.clear();
  summaries_.reserve(document_->tracks().size());
  const StereoRig* rig = document_->rig();
  std::unordered_map<TrackId, CachedError> errors;
  for (const Track& track : document_->tracks().tracks()) {
    TrackSummary summary = SummarizeTrack(track);
    if (rig) {
      CachedError entry{Fingerprint(track), 0};
      const auto cached = error_cache_.find(track.id);
      entry.error = cached != error_cache_.end() && cached->second.fingerprint == entry.fingerprint
                        ? cached->second.error
                        : MeanReprojectionError(track, *rig);
      summary.mean_reprojection_error = entry.error;
      errors.emplace(track.id, entry);
    }
    summaries_.push_back(summary);
  }
  error_cache_ = std::move(errors);
  endResetModel();
}

void TrackTableModel::applyEdit(const QSet<TrackId>& ids) {
  std::vector<TrackId> sorted(ids.begin(), ids.end());
  std::sort(sorted.begin(), sorted.end());
  for (TrackId id : sorted) {
    const Track* track = document_->tracks().Find(id);
    const auto it = std::lower_bound(summaries_.begin(), summaries_.end(), id,
                                     [](const TrackSummary& s, TrackId v) { return s.id < v; });
    const int row = static_cast<int>(it - summaries_.begin());
    const bool present = it != summaries_.end() && it->id == id;
    if (present && track) {
      *it = SummarizeTrack(*track, document_->rig());
      emit dataChanged(index(row, 0), index(row, kColumnCount - 1));
    } else if (present) {
      beginRemoveRows({}, row, row);
      summaries_.erase(it);
      endRemoveRows();
    } else if (track) {
      beginInsertRows({}, row, row);
      summaries_.insert(it, SummarizeTrack(*track, document_->rig()));
      endInsertRows();
    }
  }
}

int TrackTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(summaries_.size());
}

int TrackTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

int TrackTableModel::rowOf(TrackId id) const {
  const auto it = std::lower_bound(summaries_.begin(), summaries_.end(), id,
                                   [](const TrackSummary& s, TrackId v) { return s.id < v; });
  return it != summaries_.end() && it->id == id ? static_cast<int>(it - summaries_.begin()) : -1;
}

QVariant TrackTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(summaries_.size())) return {};
  const TrackSummary& s = summaries_[index.row()];
  if (role == kTrackIdRole) return QVariant::fromValue<qlonglong>(s.id);
  if (role == Qt::DecorationRole && index.column() == kId) return TrackColor(s.id);
  if (index.column() == kVerified) return verifiedData(s, role);
  if (role == Qt::TextAlignmentRole && index.column() != kLabel && index.column() != kFlags) {
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role == kSortRole) {
    switch (index.column()) {
      case kId:
        return QVariant::fromValue<qlonglong>(s.id);
      case kLabel:
        return s.label;
      case kFirstFrame:
        return s.first_frame;
      case kLastFrame:
        return s.last_frame;
      case kLength:
        return s.length;
      // Unknown values sort last in ascending order.
      case kMeanSpeed:
        return std::isnan(s.mean_speed) ? std::numeric_limits<double>::infinity() : s.mean_speed;
      case kMeanReprojectionError:
        return std::isnan(s.mean_reprojection_error) ? std::numeric_limits<double>::infinity()
                                                     : s.mean_reprojection_error;
      case kFlags:
        return QString::fromStdString(FormatPointFlags(s.flags));
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  switch (index.column()) {
    case kId:
      return QString::number(s.id);
    case kLabel:
      return s.label;
    case kFirstFrame:
      return s.first_frame;
    case kLastFrame:
      return s.last_frame;
    case kLength:
      return s.length;
    case kMeanSpeed:
      return FormatNumber(s.mean_speed, 4);
    case kMeanReprojectionError:
      return FormatNumber(s.mean_reprojection_error, 2);
    case kFlags:
      return QString::fromStdString(FormatPointFlags(s.flags));
    default:
      return {};
  }
}

QVariant TrackTableModel::verifiedData(const TrackSummary& s, int role) const {
  switch (role) {
    case Qt::DisplayRole:
      switch (s.verification) {
        case Verification::kAll:
          return QStringLiteral("\u2713");
        case Verification::kSome:
          return QStringLiteral("(\u2713)");
        case Verification::kNone:
          return QString();
      }
      return {};
    case kSortRole:  // verified first in descending order
      return s.verification == Verification::kAll ? 2 : s.verification == Verification::kSome;
    case Qt::TextAlignmentRole:
      return QVariant(Qt::AlignCenter);
    case Qt::ForegroundRole:
      if (s.verification == Verification::kAll) return QBrush(QColor(30, 140, 60));
      if (s.verification == Verification::kSome) return QBrush(QColor(130, 130, 130));
      return {};
    case Qt::FontRole:
      if (s.verification == Verification::kAll) {
        QFont font;
        font.setBold(true);
        return font;
      }
      return {};
    case Qt::ToolTipRole:
      switch (s.verification) {
        case Verification::kAll:
          return tr("Track %1 is verified: a person checked all of its points.").arg(s.id);
        case Verification::kSome:
          return tr("Track %1 is partly verified: %2 of its %3 points are checked.")
              .arg(s.id)
              .arg(s.verified_points)
              .arg(s.length);
        case Verification::kNone:
          return tr("Track %1 is not verified yet.").arg(s.id);
      }
      return {};
    default:
      return {};
  }
}

QVariant TrackTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case kId:
        return tr("Id");
      case kVerified:
        return QStringLiteral("\u2713");
      case kLabel:
        return tr("Label");
      case kFirstFrame:
        return tr("First");
      case kLastFrame:
        return tr("Last");
      case kLength:
        return tr("Length");
      case kMeanSpeed:
        return tr("Speed");
      case kMeanReprojectionError:
        return tr("Reproj. error");
      case kFlags:
        return tr("Flags");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case kId:
        return tr("Track id, stable across edits");
      case kVerified:
        return tr(
            "Verified: \u2713 when a person checked every point (Tracks > Mark Verified, V), "
            "a faint (\u2713) when only some points are checked. Re-runs keep verified tracks.");
      case kFirstFrame:
        return tr("First frame in which the track is present");
      case kLastFrame:
        return tr("Last frame in which the track is present");
      case kLength:
        return tr("Number of frames with a point");
      case kMeanSpeed:
        return tr("Mean 3D speed, in world units per frame");
      case kMeanReprojectionError:
        return tr(
            "Mean distance in pixels between the 3D point's projections and the "
            "image positions it was made from");
      case kFlags:
        return tr(
            "Flags of any point: manual, interpolated, one_view (seen by one camera), verified");
      default:
        return {};
    }
  }
  return {};
}

}  // namespace swarmtrack
