#include "core/tracks/track_edits.h"

#include "core/base/error.h"
#include "core/geometry/epipolar.h"
#include "core/geometry/triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <utility>

namespace swarmtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void Invalid(const std::string& message) {
  throw Error(ErrorCode::kInvalidArgument, message);
}

std::string TrackName(TrackId id) { return "track " + std::to_string(id); }

const Track& RequireTrack(const TrackSet& tracks, TrackId id) {
  const Track* track = tracks.Find(id);
  if (track == nullptr) Invalid("there is no " + TrackName(id));
  return *track;
}

bool ById(const Track& a, const Track& b) { return a.id < b.id; }

TrackEdit MakeEdit(std::string description, std::vector<Track> removed, std::vector<Track> added) {
  TrackEdit edit;
  edit.description = std::move(description);
  edit.removed = std::move(removed);
  edit.added = std::move(added);
  std::sort(edit.removed.begin(), edit.removed.end(), ById);
  std::sort(edit.added.begin(), edit.added.end(), ById);
  return edit;
}

// Replaces one track by its edited version.
TrackEdit ReplaceTrack(std::string description, const Track& before, Track after) {
  std::vector<Track> removed{before};
  std::vector<Track> added;
  if (!after.empty()) added.push_back(std::move(after));
  return MakeEdit(std::move(description), std::move(removed), std::move(added));
}

// --- Interpolation on (frame, value) samples ---

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

template <int N>
struct Samples {
  std::vector<double> t;
  std::vector<Vec<N>> v;
};

// Value at time t between samples k and k+1.
template <int N>
Vec<N> Interpolate(const Samples<N>& s, size_t k, double t, InterpolationMethod method) {
  const double t0 = s.t[k], t1 = s.t[k + 1];
  const double u = (t - t0) / (t1 - t0);
  if (method == InterpolationMethod::kLinear || s.t.size() == 2) {
    return (1.0 - u) * s.v[k] + u * s.v[k + 1];
  }
  if (method == InterpolationMethod::kCatmullRom) {
    // Tangents by finite differences on the observed side of the gap (the
    // chord where that side has a single point), so the fill follows the
    // motion seen before and after it rather than the chord across it.
    const Vec<N> chord = (s.v[k + 1] - s.v[k]) / (t1 - t0);
    const Vec<N> m0 = k > 0 ? Vec<N>((s.v[k] - s.v[k - 1]) / (t0 - s.t[k - 1])) : chord;
    const Vec<N> m1 =
        k + 2 < s.t.size() ? Vec<N>((s.v[k + 2] - s.v[k + 1]) / (s.t[k + 2] - t1)) : chord;
    const double h = t1 - t0;
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * s.v[k] + (u3 - 2 * u2 + u) * h * m0 +
           (-2 * u3 + 3 * u2) * s.v[k + 1] + (u3 - u2) * h * m1;
  }
  // Natural cubic spline: second derivatives M with M_0 = M_n = 0 (Thomas algorithm).
  const size_t n = s.t.size();
  std::vector<Vec<N>> m(n, Vec<N>::Zero());
  if (n > 2) {
    std::vector<double> c_prime(n, 0.0);
    std::vector<Vec<N>> d_prime(n, Vec<N>::Zero());
    for (size_t i = 1; i + 1 < n; ++i) {
      const double h0 = s.t[i] - s.t[i - 1], h1 = s.t[i + 1] - s.t[i];
      const double a = h0, b = 2 * (h0 + h1), c = h1;
      const Vec<N> d = 6 * ((s.v[i + 1] - s.v[i]) / h1 - (s.v[i] - s.v[i - 1]) / h0);
      const double denom = b - a * c_prime[i - 1];
      c_prime[i] = c / denom;
      d_prime[i] = (d - a * d_prime[i - 1]) / denom;
    }
    for (size_t i = n - 2; i >= 1; --i) {
      m[i] = d_prime[i] - c_prime[i] * m[i + 1];
    }
  }
  const double h = t1 - t0;
  const double a = (t1 - t) / h, b = (t - t0) / h;
  return a * s.v[k] + b * s.v[k + 1] +
         ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * (h * h) / 6.0;
}

// Samples of one quantity of a track near the gap after points[k]: up to
// 4 points on each side that have the quantity, and the index of the
// sample that starts the gap.
template <int N, typename Get, typename Has>
Samples<N> GapSamples(const Track& track, size_t k, Get get, Has has, size_t* gap_start) {
  constexpr int kSide = 4;
  std::vector<size_t> before, after;
  for (size_t i = k + 1; i-- > 0 && static_cast<int>(before.size()) < kSide;) {
    if (has(track.points[i])) before.push_back(i);
  }
  for (size_t i = k + 1; i < track.points.size() && static_cast<int>(after.size()) < kSide; ++i) {
    if (has(track.points[i])) after.push_back(i);
  }
  Samples<N> samples;
  for (size_t j = before.size(); j-- > 0;) {
    samples.t.push_back(track.points[before[j]].frame);
    samples.v.push_back(get(track.points[before[j]]));
  }
  *gap_start = samples.t.size() - 1;
  for (size_t i : after) {
    samples.t.push_back(track.points[i].frame);
    samples.v.push_back(get(track.points[i]));
  }
  return samples;
}

// New points for the frames strictly between points[k] and points[k + 1].
std::vector<TrackPoint> FillGap(const Track& track, size_t k, InterpolationMethod method,
                                const StereoRig* rig) {
  const TrackPoint& p0 = track.points[k];
  const TrackPoint& p1 = track.points[k + 1];
  std::vector<TrackPoint> filled;
  const auto frames = [&](auto&& make) {
    for (FrameIndex f = p0.frame + 1; f < p1.frame; ++f) {
      TrackPoint point;
      point.frame = f;
      point.flags = kFlagInterpolated;
      make(&point);
      filled.push_back(point);
    }
  };
  if (p0.HasPosition() && p1.HasPosition()) {
    size_t start = 0;
    const Samples<3> s = GapSamples<3>(
        track, k, [](const TrackPoint& p) { return p.position; },
        [](const TrackPoint& p) { return p.HasPosition(); }, &start);
    const bool project = rig != nullptr && rig->HasMetric();
    frames([&](TrackPoint* point) {
      point->position = Interpolate(s, start, point->frame, method);
      if (project && rig->left.IsInFront(point->position) &&
          rig->right.IsInFront(point->position)) {
        point->left = rig->left.Project(point->position);
        point->right = rig->right.Project(point->position);
      }
    });
    if (project) {
      for (const TrackPoint& point : filled) {
        if (!point.HasLeft()) {
          Invalid(TrackName(track.id) + ": the interpolated 3D point at frame " +
                  std::to_string(point.frame) + " is behind a camera");
        }
      }
    }
    return filled;
  }
  const bool left = p0.HasLeft() && p1.HasLeft();
  const bool right = p0.HasRight() && p1.HasRight();
  if (!left && !right) {
    Invalid(TrackName(track.id) + ": the points at frames " + std::to_string(p0.frame) + " and " +
            std::to_string(p1.frame) + " share no position (3D or one image) to interpolate");
  }
  size_t left_start = 0, right_start = 0;
  Samples<2> ls, rs;
  if (left) {
    ls = GapSamples<2>(
        track, k, [](const TrackPoint& p) { return p.left; },
        [](const TrackPoint& p) { return p.HasLeft(); }, &left_start);
  }
  if (right) {
    rs = GapSamples<2>(
        track, k, [](const TrackPoint& p) { return p.right; },
        [](const TrackPoint& p) { return p.HasRight(); }, &right_start);
  }
  frames([&](TrackPoint* point) {
    if (left) point->left = Interpolate(ls, left_start, point->frame, method);
    if (right) point->right = Interpolate(rs, right_start, point->frame, method);
  });
  return filled;
}

template <int N>
Vec<N> MeanOfKnown(const Vec<N>& a, const Vec<N>& b) {
  if (a.hasNaN()) return b;
  if (b.hasNaN()) return a;
  return 0.5 * (a + b);
}

TrackPoint AveragePoints(const TrackPoint& a, const TrackPoint& b, const StereoRig* rig) {
  TrackPoint mean;
  mean.frame = a.frame;
  mean.position = MeanOfKnown<3>(a.position, b.position);
  if (rig != nullptr && rig->HasMetric() && a.HasPosition() && b.HasPosition() &&
      rig->left.IsInFront(mean.position) && rig->right.IsInFront(mean.position)) {
    // Re-projected, so that the mean's 2D and 3D agree exactly.
    mean.left = rig->left.Project(mean.position);
    mean.right = rig->right.Project(mean.position);
  } else {
    mean.left = MeanOfKnown<2>(a.left, b.left);
    mean.right = MeanOfKnown<2>(a.right, b.right);
  }
  // A made-up point matches no detection and is neither verified nor
  // interpolated; it stays manual if either was.
  mean.flags = (a.flags | b.flags) & kFlagManual;
  return mean;
}

void CheckFrame(FrameIndex frame) {
  if (frame < 0 || frame > kMaxFrameIndex) {
    Invalid("frame " + std::to_string(frame) + " is outside [0, " + std::to_string(kMaxFrameIndex) +
            "]");
  }
}

void CheckPixel(const Eigen::Vector2d& pixel, const char* name) {
  if (!pixel.allFinite()) Invalid(std::string("the ") + name + " image position is not finite");
}

// Sets the 3D position and the errors from the point's image positions.
void Retriangulate(const StereoRig& rig, TrackPoint* point, PointEditResult* result) {
  point->position = Eigen::Vector3d::Constant(kNaN);
  if (!rig.HasMetric() || !point->HasLeft() || !point->HasRight()) return;
  const Triangulation triangulation = Triangulate(rig, point->left, point->right);
  if (!triangulation.ok || triangulation.behind_camera) {
    Invalid("the image positions (" + std::to_string(point->left.x()) + ", " +
            std::to_string(point->left.y()) + ") and (" + std::to_string(point->right.x()) + ", " +
            std::to_string(point->right.y()) +
            ") do not triangulate to a point in front of both cameras");
  }
  point->position = triangulation.point;
  result->left_error_px = triangulation.left_error_px;
  result->right_error_px = triangulation.right_error_px;
}

}  // namespace

TrackEdit TrackEdit::Inverse() const { return MakeEdit("Undo " + description, added, removed); }

std::vector<TrackId> TrackEdit::AffectedIds() const {
  std::vector<TrackId> ids;
  for (const Track& track : removed) ids.push_back(track.id);
  for (const Track& track : added) ids.push_back(track.id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

void ApplyEdit(TrackSet* tracks, const TrackEdit& edit) {
  std::unordered_set<TrackId> removed_ids;
  for (const Track& track : edit.removed) {
    const Track* current = tracks->Find(track.id);
    if (current == nullptr || *current != track) {
      Invalid("cannot apply '" + edit.description + "': " + TrackName(track.id) +
              (current == nullptr ? " is missing" : " has changed since the edit was made"));
    }
    if (!removed_ids.insert(track.id).second) {
      Invalid("cannot apply '" + edit.description + "': it removes " + TrackName(track.id) +
              " twice");
    }
  }
  std::unordered_set<TrackId> added_ids;
  for (const Track& track : edit.added) {
    if ((tracks->Find(track.id) != nullptr && removed_ids.count(track.id) == 0) ||
        !added_ids.insert(track.id).second) {
      Invalid("cannot apply '" + edit.description + "': " + TrackName(track.id) +
              " already exists");
    }
    if (track.empty()) Invalid("cannot apply '" + edit.description + "': an added track is empty");
    const std::vector<std::string> problems = track.CheckInvariants();
    if (!problems.empty()) Invalid("cannot apply '" + edit.description + "': " + problems.front());
  }
  // Same id out and in: assign in place, which keeps the other tracks where they are.
  for (const Track& track : edit.added) {
    if (removed_ids.count(track.id) != 0) *tracks->Find(track.id) = track;
  }
  for (const Track& track : edit.removed) {
    if (added_ids.count(track.id) == 0) tracks->Remove(track.id);
  }
  for (const Track& track : edit.added) {
    if (removed_ids.count(track.id) == 0) tracks->Add(track);
  }
}

void RevertEdit(TrackSet* tracks, const TrackEdit& edit) {
  TrackEdit inverse;
  inverse.description = edit.description;
  inverse.removed = edit.added;
  inverse.added = edit.removed;
  ApplyEdit(tracks, inverse);
}

TrackEdit ComposeEdits(const TrackEdit& first, const TrackEdit& second) {
  std::unordered_set<TrackId> first_added, second_removed;
  for (const Track& track : first.added) first_added.insert(track.id);
  for (const Track& track : second.removed) second_removed.insert(track.id);
  std::vector<Track> removed = first.removed;
  for (const Track& track : second.removed) {
    if (first_added.count(track.id) == 0) removed.push_back(track);
  }
  std::vector<Track> added;
  for (const Track& track : first.added) {
    if (second_removed.count(track.id) == 0) added.push_back(track);
  }
  added.insert(added.end(), second.added.begin(), second.added.end());
  return MakeEdit(first.description, std::move(removed), std::move(added));
}

TrackEdit SplitTrack(const TrackSet& tracks, TrackId id, FrameIndex frame,
                     std::optional<TrackId> new_id) {
  const Track& track = RequireTrack(tracks, id);
  if (frame <= track.FirstFrame() || frame > track.LastFrame()) {
    Invalid("cannot split " + TrackName(id) + " at frame " + std::to_string(frame) +
            ": the frame must be after its first frame " + std::to_string(track.FirstFrame()) +
            " and at most its last frame " + std::to_string(track.LastFrame()));
  }
  const TrackId second_id = new_id.value_or(tracks.NextFreeId());
  if (second_id < 0) Invalid("track ids must be >= 0, got " + std::to_string(second_id));
  if (tracks.Find(second_id) != nullptr) {
    Invalid("cannot split " + TrackName(id) + " into " + TrackName(second_id) +
            ": that id is already used");
  }
  const auto cut =
      std::lower_bound(track.points.begin(), track.points.end(), frame,
                       [](const TrackPoint& point, FrameIndex f) { return point.frame < f; });
  Track first{id, track.label, std::vector<TrackPoint>(track.points.begin(), cut)};
  Track second{second_id, track.label, std::vector<TrackPoint>(cut, track.points.end())};
  return MakeEdit("Split " + TrackName(id) + " at frame " + std::to_string(frame), {track},
                  {std::move(first), std::move(second)});
}

TrackEdit MergeTracks(const TrackSet& tracks, TrackId a, TrackId b, const MergeOptions& options,
                      const StereoRig* rig) {
  if (a == b) Invalid("cannot merge " + TrackName(a) + " with itself");
  const Track& track_a = RequireTrack(tracks, a);
  const Track& track_b = RequireTrack(tracks, b);
  Track merged{a, track_a.label.empty() ? track_b.label : track_a.label, {}};
  std::vector<bool> from_a;  // origin of each merged point, for finding the junction gaps
  merged.points.reserve(track_a.size() + track_b.size());
  size_t i = 0, j = 0;
  while (i < track_a.size() || j < track_b.size()) {
    const bool take_a = j == track_b.size() ||
                        (i < track_a.size() && track_a.points[i].frame < track_b.points[j].frame);
    const bool take_b = i == track_a.size() ||
                        (j < track_b.size() && track_b.points[j].frame < track_a.points[i].frame);
    if (take_a) {
      merged.points.push_back(track_a.points[i++]);
      from_a.push_back(true);
    } else if (take_b) {
      merged.points.push_back(track_b.points[j++]);
      from_a.push_back(false);
    } else {
      const TrackPoint& pa = track_a.points[i++];
      const TrackPoint& pb = track_b.points[j++];
      switch (options.overlap) {
        case MergeOverlap::kKeepA:
          merged.points.push_back(pa);
          break;
        case MergeOverlap::kKeepB:
          merged.points.push_back(pb);
          break;
        case MergeOverlap::kAverage:
          merged.points.push_back(AveragePoints(pa, pb, rig));
          break;
      }
      from_a.push_back(options.overlap != MergeOverlap::kKeepB);
    }
  }
  if (options.join_gaps) {
    std::vector<TrackPoint> filled;
    for (size_t k = 0; k + 1 < merged.size(); ++k) {
      if (from_a[k] != from_a[k + 1] && merged.points[k + 1].frame > merged.points[k].frame + 1) {
        for (TrackPoint& point : FillGap(merged, k, options.gap_method, rig)) {
          filled.push_back(point);
        }
      }
    }
    if (!filled.empty()) {
      merged.points.insert(merged.points.end(), filled.begin(), filled.end());
      std::sort(merged.points.begin(), merged.points.end(),
                [](const TrackPoint& p, const TrackPoint& q) { return p.frame < q.frame; });
    }
  }
  return MakeEdit("Merge " + TrackName(b) + " into " + TrackName(a), {track_a, track_b},
                  {std::move(merged)});
}

TrackEdit SwapTracks(const TrackSet& tracks, TrackId a, TrackId b, FrameIndex frame) {
  if (a == b) Invalid("cannot swap " + TrackName(a) + " with itself");
  const Track& track_a = RequireTrack(tracks, a);
  const Track& track_b = RequireTrack(tracks, b);
  const auto split = [frame](const Track& track) {
    return std::lower_bound(track.points.begin(), track.points.end(), frame,
                            [](const TrackPoint& point, FrameIndex f) { return point.frame < f; });
  };
  const auto cut_a = split(track_a);
  const auto cut_b = split(track_b);
  if (cut_a == track_a.points.end() && cut_b == track_b.points.end()) {
    Invalid("cannot swap " + TrackName(a) + " and " + TrackName(b) + " from frame " +
            std::to_string(frame) + ": neither has a point at or after it");
  }
  Track new_a{a, track_a.label, std::vector<TrackPoint>(track_a.points.begin(), cut_a)};
  new_a.points.insert(new_a.points.end(), cut_b, track_b.points.end());
  Track new_b{b, track_b.label, std::vector<TrackPoint>(track_b.points.begin(), cut_b)};
  new_b.points.insert(new_b.points.end(), cut_a, track_a.points.end());
  std::vector<Track> added;
  if (!new_a.empty()) added.push_back(std::move(new_a));
  if (!new_b.empty()) added.push_back(std::move(new_b));
  return MakeEdit(
      "Swap " + TrackName(a) + " and " + TrackName(b) + " from frame " + std::to_string(frame),
      {track_a, track_b}, std::move(added));
}

TrackEdit RelabelTrack(const TrackSet& tracks, TrackId id, std::optional<TrackId> new_id,
                       std::optional<std::string> label) {
  const Track& track = RequireTrack(tracks, id);
  if (!new_id && !label) Invalid("relabel " + TrackName(id) + ": give a new id or a label");
  Track renamed = track;
  std::string description = "Relabel " + TrackName(id);
  if (new_id && *new_id != id) {
    if (*new_id < 0) Invalid("track ids must be >= 0, got " + std::to_string(*new_id));
    if (tracks.Find(*new_id) != nullptr) {
      Invalid("cannot give " + TrackName(id) + " the id " + std::to_string(*new_id) +
              ": another track already has it");
    }
    renamed.id = *new_id;
    description += " as " + std::to_string(*new_id);
  }
  if (label) {
    renamed.label = *label;
    description += " '" + *label + "'";
  }
  return MakeEdit(std::move(description), {track}, {std::move(renamed)});
}

TrackEdit DeleteTrack(const TrackSet& tracks, TrackId id) {
  return MakeEdit("Delete " + TrackName(id), {RequireTrack(tracks, id)}, {});
}

TrackEdit DeletePoints(const TrackSet& tracks, TrackId id, FrameIndex first, FrameIndex last) {
  const Track& track = RequireTrack(tracks, id);
  if (first > last) {
    Invalid("the frame range [" + std::to_string(first) + ", " + std::to_string(last) +
            "] is empty");
  }
  Track kept{id, track.label, {}};
  for (const TrackPoint& point : track.points) {
    if (point.frame < first || point.frame > last) kept.points.push_back(point);
  }
  if (kept.size() == track.size()) {
    Invalid(TrackName(id) + " has no point in frames [" + std::to_string(first) + ", " +
            std::to_string(last) + "]");
  }
  return ReplaceTrack("Delete frames " + std::to_string(first) + "-" + std::to_string(last) +
                          " of " + TrackName(id),
                      track, std::move(kept));
}

TrackEdit SetVerified(const TrackSet& tracks, TrackId id, bool verified,
                      std::optional<FrameIndex> first, std::optional<FrameIndex> last) {
  const Track& track = RequireTrack(tracks, id);
  const FrameIndex lo = first.value_or(std::numeric_limits<FrameIndex>::min());
  const FrameIndex hi = last.value_or(std::numeric_limits<FrameIndex>::max());
  Track marked = track;
  int count = 0;
  for (TrackPoint& point : marked.points) {
    if (point.frame < lo || point.frame > hi) continue;
    ++count;
    if (verified) {
      point.flags |= kFlagVerified;
    } else {
      point.flags &= static_cast<uint8_t>(~kFlagVerified);
    }
  }
  if (count == 0) {
    Invalid(TrackName(id) + " has no point in frames [" + std::to_string(lo) + ", " +
            std::to_string(hi) + "]");
  }
  return ReplaceTrack(std::string(verified ? "Verify " : "Unverify ") + TrackName(id), track,
                      std::move(marked));
}

int NearestDetection(const std::vector<Detection>& detections, const Eigen::Vector2d& pixel,
                     double radius_px) {
  int best = -1;
  double best_distance = radius_px;
  for (size_t i = 0; i < detections.size(); ++i) {
    const double distance = std::hypot(detections[i].x - pixel.x(), detections[i].y - pixel.y());
    if (distance <= best_distance) {
      best = static_cast<int>(i);
      best_distance = distance;
    }
  }
  return best;
}

PointEditResult CorrectPoint(const TrackSet& tracks, const StereoRig& rig, TrackId id,
                             FrameIndex frame, View view, const Eigen::Vector2d& pixel,
                             const std::vector<Detection>* detections,
                             const PointEditOptions& options) {
  const Track& track = RequireTrack(tracks, id);
  const TrackPoint* existing = track.At(frame);
  if (existing == nullptr) {
    Invalid(TrackName(id) + " has no point at frame " + std::to_string(frame) +
            " (add one instead)");
  }
  CheckPixel(pixel, view == View::kLeft ? "left" : "right");
  PointEditResult result;
  TrackPoint point = *existing;
  Eigen::Vector2d target = pixel;
  int snapped = -1;
  if (detections != nullptr && options.snap_radius_px > 0) {
    snapped = NearestDetection(*detections, pixel, options.snap_radius_px);
    if (snapped >= 0) target = {(*detections)[snapped].x, (*detections)[snapped].y};
  }
  if (view == View::kLeft) {
    point.left = target;
    point.left_index = snapped;
    result.left_snapped = snapped;
  } else {
    point.right = target;
    point.right_index = snapped;
    result.right_snapped = snapped;
  }
  point.flags = static_cast<uint8_t>((point.flags | kFlagManual) & ~kFlagInterpolated);
  Retriangulate(rig, &point, &result);
  Track corrected = track;
  corrected.SetPoint(point);
  result.point = point;
  result.edit =
      ReplaceTrack("Move the " + std::string(view == View::kLeft ? "left" : "right") +
                       " point of " + TrackName(id) + " at frame " + std::to_string(frame),
                   track, std::move(corrected));
  return result;
}

PointEditResult AddPoint(const TrackSet& tracks, const StereoRig& rig, std::optional<TrackId> id,
                         FrameIndex frame, const Eigen::Vector2d& left_pixel,
                         const Eigen::Vector2d& right_pixel,
                         const std::vector<Detection>* left_detections,
                         const std::vector<Detection>* right_detections,
                         const PointEditOptions& options) {
  CheckFrame(frame);
  CheckPixel(left_pixel, "left");
  CheckPixel(right_pixel, "right");
  const Track* track = nullptr;
  if (id) {
    track = &RequireTrack(tracks, *id);
    if (track->At(frame) != nullptr) {
      Invalid(TrackName(*id) + " already has a point at frame " + std::to_string(frame) +
              " (correct it instead)");
    }
  }
  PointEditResult result;
  TrackPoint point;
  point.frame = frame;
  point.flags = kFlagManual;
  point.left = left_pixel;
  point.right = right_pixel;
  if (options.snap_radius_px > 0 && left_detections != nullptr) {
    result.left_snapped = NearestDetection(*left_detections, left_pixel, options.snap_radius_px);
    if (result.left_snapped >= 0) {
      const Detection& d = (*left_detections)[result.left_snapped];
      point.left = {d.x, d.y};
    }
  }
  if (options.snap_radius_px > 0 && right_detections != nullptr) {
    double best = options.snap_radius_px;
    for (size_t i = 0; i < right_detections->size(); ++i) {
      const Eigen::Vector2d candidate((*right_detections)[i].x, (*right_detections)[i].y);
      const double distance = (candidate - right_pixel).norm();
      if (distance > best) continue;
      if (EpipolarDistance(rig, View::kLeft, point.left, candidate) >
          options.epipolar_tolerance_px) {
        continue;
      }
      best = distance;
      result.right_snapped = static_cast<int>(i);
    }
    if (result.right_snapped >= 0) {
      const Detection& d = (*right_detections)[result.right_snapped];
      point.right = {d.x, d.y};
    }
  }
  point.left_index = result.left_snapped;
  point.right_index = result.right_snapped;
  Retriangulate(rig, &point, &result);
  result.point = point;
  if (track != nullptr) {
    Track extended = *track;
    extended.SetPoint(point);
    result.edit =
        ReplaceTrack("Add a point to " + TrackName(*id) + " at frame " + std::to_string(frame),
                     *track, std::move(extended));
  } else {
    const TrackId new_id = tracks.NextFreeId();
    result.edit = MakeEdit("Create " + TrackName(new_id) + " at frame " + std::to_string(frame), {},
                           {Track{new_id, "", {point}}});
  }
  return result;
}

TrackEdit InterpolateGap(const TrackSet& tracks, TrackId id, FrameIndex frame,
                         InterpolationMethod method, const StereoRig* rig) {
  const Track& track = RequireTrack(tracks, id);
  const auto after =
      std::lower_bound(track.points.begin(), track.points.end(), frame,
                       [](const TrackPoint& point, FrameIndex f) { return point.frame < f; });
  if (after == track.points.begin() || after == track.points.end() || after->frame == frame) {
    Invalid("frame " + std::to_string(frame) + " is not inside a gap of " + TrackName(id) +
            " (frames " + std::to_string(track.FirstFrame()) + "-" +
            std::to_string(track.LastFrame()) + ")");
  }
  const size_t k = static_cast<size_t>(after - track.points.begin()) - 1;
  std::vector<TrackPoint> filled = FillGap(track, k, method, rig);
  Track interpolated{id, track.label, {}};
  interpolated.points.reserve(track.size() + filled.size());
  interpolated.points.insert(interpolated.points.end(), track.points.begin(), after);
  interpolated.points.insert(interpolated.points.end(), filled.begin(), filled.end());
  interpolated.points.insert(interpolated.points.end(), after, track.points.end());
  return ReplaceTrack("Interpolate frames " + std::to_string(track.points[k].frame + 1) + "-" +
                          std::to_string(after->frame - 1) + " of " + TrackName(id),
                      track, std::move(interpolated));
}

}  // namespace swarmtrack
