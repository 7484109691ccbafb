#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/geometry/triangulation.h"
#include "core/io/detections.h"
#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// A reversible change of a TrackSet, stored as the affected tracks whole:
// the exact tracks it takes out and the exact tracks it puts in. Undo puts
// the removed tracks back bit for bit, so undo/redo is exact. Only the
// affected tracks are copied (a few per edit), never the whole set; tracks
// are referred to by their stable id, never by pointer.
//
// Every edit function below is pure: it validates the request against a
// const TrackSet and returns the edit, or throws Error(kInvalidArgument)
// with a clear message. Nothing changes until ApplyEdit. A GUI undo command
// computes the edit once (in its constructor), then redo() = ApplyEdit and
// undo() = RevertEdit.
struct TrackEdit {
  std::string description;     // one line for the undo history, e.g. "Split track 7 at frame 120"
  std::vector<Track> removed;  // tracks as they were before, sorted by id
  std::vector<Track> added;    // tracks as they are after, sorted by id

  // The edit that undoes this one (removed and added exchanged).
  TrackEdit Inverse() const;
  // Ids of the tracks that the edit removes, changes or creates, sorted, unique.
  std::vector<TrackId> AffectedIds() const;
  bool empty() const { return removed.empty() && added.empty(); }
};

// Applies an edit (redo). Checks first that every removed track is in the
// set exactly as recorded and that no added id would collide; throws
// Error(kInvalidArgument) and changes nothing otherwise.
void ApplyEdit(TrackSet* tracks, const TrackEdit& edit);
// Undoes an edit that was applied to this set.
void RevertEdit(TrackSet* tracks, const TrackEdit& edit);
// One edit with the effect of `first` followed by `second` (for merging a
// drag's steps into one undo step, QUndoCommand::mergeWith). Keeps
// first's description.
TrackEdit ComposeEdits(const TrackEdit& first, const TrackEdit& second);

// --- Structure ---

// Splits track `id` before `frame`: points at frames >= frame move to a new
// track (id `new_id`, or tracks.NextFreeId()), with the same label. The
// frame must lie in (FirstFrame, LastFrame] so that both parts are non-empty.
TrackEdit SplitTrack(const TrackSet& tracks, TrackId id, FrameIndex frame,
                     std::optional<TrackId> new_id = std::nullopt);

// What a merge keeps where both tracks have a point.
enum class MergeOverlap {
  kKeepA,    // the first track's point
  kKeepB,    // the second track's point
  kAverage,  // the mean 3D point, re-projected with a metric rig (else the mean of each part)
};

// How missing frames are filled in.
enum class InterpolationMethod {
  kLinear,       // straight line between the two bracketing points
  kCatmullRom,   // Catmull-Rom-style cubic Hermite, tangents from the points beside the gap
  kNaturalCubic  // natural cubic spline through up to 4 known points on each side of the gap
};

struct MergeOptions {
  MergeOverlap overlap = MergeOverlap::kKeepA;  // choice for frames present in both tracks
  bool join_gaps = false;  // interpolate the gaps between a point of A and a point of B
  InterpolationMethod gap_method = InterpolationMethod::kLinear;  // used when join_gaps
};

// Merges track b into track a: the result keeps a's id and label (b's label
// when a's is empty); b is removed. Needs a != b, both present. The rig is
// used for averaging and for re-projecting interpolated points; it may be
// null (then 3D and 2D are averaged component-wise and gaps get no 2D).
TrackEdit MergeTracks(const TrackSet& tracks, TrackId a, TrackId b, const MergeOptions& options,
                      const StereoRig* rig = nullptr);

// Exchanges the points of tracks a and b at frames >= frame (the fix for an
// identity switch). Labels stay with their ids. A track left without points
// is removed (undo brings it back). Throws when neither track has a point at
// or after the frame.
TrackEdit SwapTracks(const TrackSet& tracks, TrackId a, TrackId b, FrameIndex frame);

// Gives track `id` a new id (>= 0, not used by another track) and/or a new
// label. Throws on a duplicate id, naming it.
TrackEdit RelabelTrack(const TrackSet& tracks, TrackId id, std::optional<TrackId> new_id,
                       std::optional<std::string> label);

// Removes a whole track.
TrackEdit DeleteTrack(const TrackSet& tracks, TrackId id);
// Removes the points of track `id` at frames in [first, last]; removes the
// track when no point is left. Throws when the range holds no point.
TrackEdit DeletePoints(const TrackSet& tracks, TrackId id, FrameIndex first, FrameIndex last);

// Marks the points of track `id` in [first, last] (all points when the
// range is not given) verified or not. Throws when the range holds no point.
TrackEdit SetVerified(const TrackSet& tracks, TrackId id, bool verified,
                      std::optional<FrameIndex> first = std::nullopt,
                      std::optional<FrameIndex> last = std::nullopt);

// --- Points ---

// Index of the detection nearest to `pixel` within `radius_px`, or -1.
int NearestDetection(const std::vector<Detection>& detections, const Eigen::Vector2d& pixel,
                     double radius_px);

// A hand edit of one point, with what the GUI shows about it.
struct PointEditResult {
  TrackEdit edit;          // the change to apply
  TrackPoint point;        // the new point as stored
  int left_snapped = -1;   // detection index snapped to in the left view, -1 if none
  int right_snapped = -1;  // detection index snapped to in the right view, -1 if none
  double left_error_px = Triangulation::kNaN;   // reprojection error of the 3D point, left
  double right_error_px = Triangulation::kNaN;  // same, right; NaN without 3D
};

struct PointEditOptions {
  // Snap to the nearest detection within this radius (px); 0 disables snapping.
  double snap_radius_px = 0.0;
  // Adding a point: right detections farther than this from the epipolar
  // curve of the left point are not snapped to (px).
  double epipolar_tolerance_px = 3.0;
};

// Moves one view's image position of the existing point (id, frame) to
// `pixel`, optionally snapped to a detection of that view and frame
// (`detections` may be null), records the detection index (-1 when not
// snapped), flags the point manual (not interpolated), and re-triangulates
// with the rig when both views are known and the rig is metric; otherwise
// the 3D position becomes unknown (NaN), so 2D and 3D never disagree.
// Throws when the point does not exist or the rays do not triangulate.
PointEditResult CorrectPoint(const TrackSet& tracks, const StereoRig& rig, TrackId id,
                             FrameIndex frame, View view, const Eigen::Vector2d& pixel,
                             const std::vector<Detection>* detections,
                             const PointEditOptions& options);

// Adds a hand-placed point at `frame` to track `id` (a new track with
// tracks.NextFreeId() when id is not given) from a left and a right click.
// The right click snaps to the nearest right detection within
// snap_radius_px that lies within epipolar_tolerance_px of the left
// point's epipolar curve; the left click snaps to left detections within
// snap_radius_px. Triangulated (metric rig), flagged manual. Throws when
// the track already has a point at that frame or the rays do not triangulate.
PointEditResult AddPoint(const TrackSet& tracks, const StereoRig& rig, std::optional<TrackId> id,
                         FrameIndex frame, const Eigen::Vector2d& left_pixel,
                         const Eigen::Vector2d& right_pixel,
                         const std::vector<Detection>* left_detections,
                         const std::vector<Detection>* right_detections,
                         const PointEditOptions& options);

// Fills the gap of track `id` that contains `frame` (a frame strictly
// between two consecutive points). With 3D points the 3D positions are
// interpolated and the image positions re-projected with a metric rig (NaN
// with a weak or null rig); points without 3D (weak projects) get their
// image positions interpolated directly. New points are flagged interpolated.
TrackEdit InterpolateGap(const TrackSet& tracks, TrackId id, FrameIndex frame,
                         InterpolationMethod method, const StereoRig* rig = nullptr);

}  // namespace swarmtrack
