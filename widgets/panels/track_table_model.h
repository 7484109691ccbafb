#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <QAbstractTableModel>
#include <QSet>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace swarmtrack {

class Document;

// Per-track figures shown in the table, computed once per change of tracks.
struct TrackSummary {
  TrackId id = 0;
  QString label;
  FrameIndex first_frame = 0;
  FrameIndex last_frame = 0;
  int length = 0;                      // number of frames with a point
  double mean_speed = 0;               // world units per frame; NaN without 3D positions
  double mean_reprojection_error = 0;  // pixels; NaN without a rig or 2D positions
  uint8_t flags = 0;                   // union of the points' flags
  Verification verification = Verification::kNone;  // how much a person checked
  int verified_points = 0;                          // points flagged verified
};

// The reprojection error needs a metric rig; it stays NaN without one.
TrackSummary SummarizeTrack(const Track& track, const StereoRig* rig = nullptr);

// The tracks of a Document as a table. Rows follow the track set's id order;
// sorting and filtering happen in a QSortFilterProxyModel on top, over the
// figures cached per track (recomputed when the tracks or the rig change).
class TrackTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kId,
    kVerified,  // a check mark: every point verified; a faint one: some
    kLabel,
    kFirstFrame,
    kLastFrame,
    kLength,
    kMeanSpeed,
    kMeanReprojectionError,
    kFlags,
    kColumnCount
  };
  enum Role {
    kTrackIdRole = Qt::UserRole + 1,  // TrackId (qlonglong) of the row
    kSortRole,                        // numeric value for sorting
  };

  explicit TrackTableModel(Document* document, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  // The row of a track id, or -1.
  int rowOf(TrackId id) const;
  const TrackSummary& summary(int row) const { return summaries_[row]; }

 private:
  void rebuild();
  QVariant verifiedData(const TrackSummary& summary, int role) const;
  // Updates, inserts or removes only the rows of these tracks (one edit).
  void applyEdit(const QSet<TrackId>& ids);

  // A reprojection error costs two projections per point, so it is kept per
  // track and recomputed only when the track's points change (fingerprint)
  // or the rig does.
  struct CachedError {
    uint64_t fingerprint = 0;
    double error = 0;
  };

  Document* document_;
  std::vector<TrackSummary> summaries_;
  std::unordered_map<TrackId, CachedError> error_cache_;
};

}  // namespace swarmtrack
