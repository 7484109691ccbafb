#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmtrack {

// Stable track identity: edits keep it, undo commands refer to it.
using TrackId = int64_t;
// A frame counted from 0, as in formats.md.
using FrameIndex = int;

// Flags of one track point; a bit set, written as words in the tracks CSV.
enum PointFlag : uint8_t {
  kFlagManual = 1,        // placed or moved by hand
  kFlagInterpolated = 2,  // filled in between observed frames
  kFlagVerified = 4,      // checked by a person
  kFlagOneView = 8,       // seen by one camera only: on its ray, nearest the prediction
};

// One frame of one track.
struct TrackPoint {
  FrameIndex frame = 0;  // frame index, >= 0
  // World position; NaN in a weakly calibrated project.
  Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  // Image positions the point was made from (distorted pixels); NaN if unknown.
  Eigen::Vector2d left = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector2d right = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  int left_index = -1;   // detection index in this frame's left detections, -1 if none
  int right_index = -1;  // detection index in this frame's right detections, -1 if none
  uint8_t flags = 0;     // PointFlag bits

  bool HasPosition() const { return !position.hasNaN(); }
  bool HasLeft() const { return !left.hasNaN(); }
  bool HasRight() const { return !right.hasNaN(); }
  bool HasFlag(PointFlag flag) const { return (flags & flag) != 0; }

  // Exact comparison in which NaN equals NaN, so unknown fields compare equal.
  bool operator==(const TrackPoint& other) const;
  bool operator!=(const TrackPoint& other) const { return !(*this == other); }
};

// How much of a track a person checked (kFlagVerified on its points).
enum class Verification {
  kNone,  // no point is verified (and every empty track)
  kSome,  // some points are verified, not all
  kAll,   // every point is verified (what Mark Verified does to a track)
};

// One trajectory: points sorted by frame, one per frame, gaps allowed.
// Points are a plain vector so that an edit (and its undo) can copy or swap
// whole tracks cheaply and views can binary-search a frame.
struct Track {
  TrackId id = 0;                  // unique within a TrackSet
  std::string label;               // free text, may be empty
  std::vector<TrackPoint> points;  // sorted by frame, unique frames

  bool empty() const { return points.empty(); }
  size_t size() const { return points.size(); }
  // First and last frame; the track must not be empty.
  FrameIndex FirstFrame() const;
  FrameIndex LastFrame() const;
  // The point at a frame, or nullptr. O(log n).
  const TrackPoint* At(FrameIndex frame) const;
  TrackPoint* At(FrameIndex frame);
  // kAll, kSome or kNone of the points are verified; the one answer to
  // "is this track verified" for the table, the views, Delete and re-runs.
  Verification VerifiedPoints() const;
  // Inserts a point, or replaces the one at the same frame; keeps the order.
  void SetPoint(const TrackPoint& point);
  // Removes the point at a frame; false if there was none.
  bool RemovePoint(FrameIndex frame);
  // Problems with the point order, in words; empty when valid.
  std::vector<std::string> CheckInvariants() const;

  bool operator==(const Track& other) const;
  bool operator!=(const Track& other) const { return !(*this == other); }
};

// All tracks of a project or ground truth, sorted by id, ids unique.
class TrackSet {
 public:
  TrackSet() = default;

  const std::vector<Track>& tracks() const { return tracks_; }
  size_t size() const { return tracks_.size(); }
  bool empty() const { return tracks_.empty(); }

  // The track with an id, or nullptr. O(log n). The returned pointer is
  // invalidated by Add and Remove; callers must keep the track's points
  // sorted and unique (Track::SetPoint does).
  Track* Find(TrackId id);
  const Track* Find(TrackId id) const;

  // Inserts a track at its id's place. Throws Error(kInvalidArgument) on a
  // duplicate id or points that are not sorted by unique frame. Appending in
  // id order is O(1).
  void Add(Track track);
  // Removes a track; false if there was none.
  bool Remove(TrackId id);
  // Smallest id greater than every id in the set (0 when empty).
  TrackId NextFreeId() const;

  // Largest frame of any point, -1 when there are no points.
  FrameIndex MaxFrame() const;
  int64_t PointCount() const;

  // Problems with ids and point order, in words; empty when valid.
  std::vector<std::string> CheckInvariants() const;

  bool operator==(const TrackSet& other) const { return tracks_ == other.tracks_; }
  bool operator!=(const TrackSet& other) const { return !(*this == other); }

 private:
  std::vector<Track> tracks_;
};

// The flags as formats.md writes them, e.g. "manual|interpolated" (empty for none).
std::string FormatPointFlags(uint8_t flags);

// The words of the point flags in the tracks CSV and JSON, in written order.
struct PointFlagWord {
  PointFlag flag;
  const char* word;
};
inline constexpr PointFlagWord kPointFlagWords[] = {{kFlagManual, "manual"},
                                                    {kFlagInterpolated, "interpolated"},
                                                    {kFlagOneView, "one_view"},
                                                    {kFlagVerified, "verified"}};
// The flag a word names, or nothing.
std::optional<PointFlag> ParsePointFlag(std::string_view word);
// "manual, interpolated, one_view or verified", for error messages.
std::string PointFlagWordList();

}  // namespace swarmtrack
