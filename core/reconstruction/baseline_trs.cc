#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"
#include "core/io/csv.h"
#include "core/reconstruction/baseline_stereo.h"
#include "core/reconstruction/baselines.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmtrack {
namespace {

// Steps averaged for the velocity at a segment end.
constexpr int kVelocitySteps = 3;

struct OpenSegment {
  int output = 0;  // index into the segments being built
  Eigen::Vector2d last;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  bool has_velocity = false;
};

// 2D segments of one view that stop wherever the next point is ambiguous:
// not exactly one detection near the prediction, a detection wanted by two
// segments, or a merged blob.
std::vector<ImageTrack> TrackUnambiguousSegments(const DetectionSequence& detections,
                                                 const Camera& camera, const TrsOptions& options,
                                                 const StopToken& stop) {
  std::vector<ImageTrack> segments;
  std::vector<OpenSegment> open;
  for (FrameIndex frame = 0; frame < static_cast<FrameIndex>(detections.frames.size()); ++frame) {
    ThrowIfStopped(stop, "TRS");
    const std::vector<Detection>& dets = detections.frames[frame];
    const int count = static_cast<int>(dets.size());
    std::vector<int> by_x(count);
    std::iota(by_x.begin(), by_x.end(), 0);
    std::sort(by_x.begin(), by_x.end(), [&](int a, int b) {
      return dets[a].x < dets[b].x || (dets[a].x == dets[b].x && a < b);
    });

    // Candidates of each open segment, and how many segments want each detection.
    std::vector<std::vector<int>> candidates(open.size());
    std::vector<int> wanted(count, 0);
    for (size_t s = 0; s < open.size(); ++s) {
      const OpenSegment& segment = open[s];
      const Eigen::Vector2d prediction = segment.last + segment.velocity;
      const double radius =
          segment.has_velocity ? options.ambiguity_radius_px : options.search_radius_px;
      const auto begin = std::lower_bound(by_x.begin(), by_x.end(), prediction.x() - radius,
                                          [&](int i, double x) { return dets[i].x < x; });
      for (auto it = begin; it != by_x.end() && dets[*it].x <= prediction.x() + radius; ++it) {
        if ((Eigen::Vector2d(dets[*it].x, dets[*it].y) - prediction).norm() <= radius) {
          candidates[s].push_back(*it);
          ++wanted[*it];
        }
      }
    }

    std::vector<char> used(count, 0);
    std::vector<OpenSegment> still_open;
    for (size_t s = 0; s < open.size(); ++s) {
      if (candidates[s].size() != 1) continue;
      const int d = candidates[s].front();
      if (wanted[d] != 1 || dets[d].merged) continue;
      OpenSegment segment = open[s];
      const Eigen::Vector2d pixel(dets[d].x, dets[d].y);
      ImageTrack& output = segments[segment.output];
      output.pixels.push_back(pixel);
      output.ideal.push_back(camera.UndistortPixel(pixel));
      output.indices.push_back(d);
      segment.velocity = pixel - segment.last;
      segment.has_velocity = true;
      segment.last = pixel;
      used[d] = 1;
      still_open.push_back(segment);
    }
    // Every other detection starts a segment.
    for (int d = 0; d < count; ++d) {
      if (used[d]) continue;
      const Eigen::Vector2d pixel(dets[d].x, dets[d].y);
      ImageTrack segment;
      segment.first = frame;
      segment.pixels.push_back(pixel);
      segment.ideal.push_back(camera.UndistortPixel(pixel));
      segment.indices.push_back(d);
      OpenSegment state;
      state.output = static_cast<int>(segments.size());
      state.last = pixel;
      still_open.push_back(state);
      segments.push_back(std::move(segment));
    }
    open = std::move(still_open);
  }
  segments.erase(
      std::remove_if(segments.begin(), segments.end(),
                     [&](const ImageTrack& s) { return s.size() < options.min_segment_length; }),
      segments.end());
  return segments;
}

// Mean velocity per frame over the last (or first) few steps of a segment.
Eigen::Vector3d EndVelocity(const std::vector<TrackPoint>& points, bool at_start) {
  const int n = static_cast<int>(points.size());
  const int steps = std::min(kVelocitySteps, n - 1);
  if (steps <= 0) return Eigen::Vector3d::Zero();
  const TrackPoint& a = at_start ? points[0] : points[n - 1 - steps];
  const TrackPoint& b = at_start ? points[steps] : points[n - 1];
  return (b.position - a.position) / (b.frame - a.frame);
}

// Cubic Hermite fill of the frames strictly between the end of `a` and the
// start of `b`, with the segments' end velocities as tangents.
void FillGap(const std::vector<TrackPoint>& a, const std::vector<TrackPoint>& b,
             const StereoRig& rig, std::vector<TrackPoint>* out) {
  const TrackPoint& end = a.back();
  const TrackPoint& start = b.front();
  const double span = start.frame - end.frame;
  const Eigen::Vector3d m0 = EndVelocity(a, false) * span;
  const Eigen::Vector3d m1 = EndVelocity(b, true) * span;
  for (FrameIndex f = end.frame + 1; f < start.frame; ++f) {
    const double s = (f - end.frame) / span;
    const double s2 = s * s;
    const double s3 = s2 * s;
    TrackPoint p;
    p.frame = f;
    p.position = (2 * s3 - 3 * s2 + 1) * end.position + (s3 - 2 * s2 + s) * m0 +
                 (-2 * s3 + 3 * s2) * start.position + (s3 - s2) * m1;
    p.left = rig.left.Project(p.position);
    p.right = rig.right.Project(p.position);
    p.flags = kFlagInterpolated;
    out->push_back(p);
  }
}

// Links 3D segments end-to-start across gaps of up to max_gap frames by an
// optimal assignment on the extrapolation error, and joins each chain.
std::vector<std::vector<TrackPoint>> StitchSegments(std::vector<std::vector<TrackPoint>> segments,
                                                    const StereoRig& rig,
                                                    const TrsOptions& options) {
  const int count = static_cast<int>(segments.size());
  FrameIndex frames = 0;
  for (const auto& s : segments) frames = std::max(frames, s.front().frame + 1);
  std::vector<std::vector<int>> starting_at(frames);
  for (int i = 0; i < count; ++i) starting_at[segments[i].front().frame].push_back(i);

  AssignmentProblem problem(count, count);
  for (int a = 0; a < count; ++a) {
    problem.SetMissCost(a, 1.0);
    const TrackPoint& end = segments[a].back();
    const Eigen::Vector3d end_velocity = EndVelocity(segments[a], false);
    for (int gap = 1; gap <= options.max_gap + 1 && end.frame + gap < frames; ++gap) {
      const double gate = options.stitch_gate + options.stitch_gate_per_frame * (gap - 1);
      for (int b : starting_at[end.frame + gap]) {
        const TrackPoint& start = segments[b].front();
        const Eigen::Vector3d start_velocity = EndVelocity(segments[b], true);
        const double forward = (end.position + end_velocity * gap - start.position).norm();
        const double backward = (start.position - start_velocity * gap - end.position).norm();
        const double cost = 0.5 * (forward + backward) / gate;
        if (cost < 1.0) problem.AddCandidate(a, b, cost);
      }
    }
  }
  std::vector<int> next(count, -1);
  std::vector<char> has_previous(count, 0);
  if (count > 0) {
    const auto assignment = SolveAssignment(problem);
    ST_CHECK(assignment.has_value(), "every segment end has a miss option");
    for (int a = 0; a < count; ++a) {
      next[a] = assignment->row_to_col[a];
      if (next[a] >= 0) has_previous[next[a]] = 1;
    }
  }
  // Links go forward in time, so every chain starts at a segment without a
  // predecessor and the chains cover every segment once.
  std::vector<std::vector<TrackPoint>> tracks;
  for (int head = 0; head < count; ++head) {
    if (has_previous[head]) continue;
    std::vector<TrackPoint> track = segments[head];
    for (int a = head, b = next[head]; b >= 0; a = b, b = next[b]) {
      FillGap(segments[a], segments[b], rig, &track);
      track.insert(track.end(), segments[b].begin(), segments[b].end());
    }
    tracks.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace

std::vector<std::string> TrsOptions::Validate() const {
  std::vector<std::string> problems;
  const auto positive = [&](const char* name, double value) {
    if (!(std::isfinite(value) && value > 0)) {
      problems.push_back(std::string(name) + " must be positive, got " + FormatDouble(value));
    }
  };
  positive("search_radius_px", search_radius_px);
  positive("ambiguity_radius_px", ambiguity_radius_px);
  positive("segment_gate_px", segment_gate_px);
  positive("stitch_gate", stitch_gate);
  if (!(std::isfinite(stitch_gate_per_frame) && stitch_gate_per_frame >= 0)) {
    problems.push_back("stitch_gate_per_frame must be >= 0, got " +
                       FormatDouble(stitch_gate_per_frame));
  }
  if (min_segment_length < 2) {
    problems.push_back("min_segment_length must be >= 2, got " +
                       std::to_string(min_segment_length));
  }
  if (matching_rounds < 1) {
    problems.push_back("matching_rounds must be >= 1, got " + std::to_string(matching_rounds));
  }
  if (max_gap < 0) problems.push_back("max_gap must be >= 0, got " + std::to_string(max_gap));
  return problems;
}

TrackSet ReconstructTrs(const DetectionSequence& left, const DetectionSequence& right,
                        const StereoRig& rig, const TrsOptions& options, const StopToken& stop) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, "TRS: " + problems.front());
  RequireMetricRig(rig, "TRS");
  const std::vector<ImageTrack> left_segments =
      TrackUnambiguousSegments(left, rig.left, options, stop);
  const std::vector<ImageTrack> right_segments =
      TrackUnambiguousSegments(right, rig.right, options, stop);
  const std::vector<ImageTrackPair> pairs =
      MatchImageTracks(left_segments, right_segments, rig, options.segment_gate_px,
                       options.min_segment_length, options.matching_rounds);
  ThrowIfStopped(stop, "TRS");
  std::vector<std::vector<TrackPoint>> segments;
  for (const ImageTrackPair& pair : pairs) {
    std::vector<TrackPoint> points = TriangulatePair(
        left_segments[pair.left], right_segments[pair.right], pair.first, pair.last, rig);
    if (static_cast<int>(points.size()) >= 2) segments.push_back(std::move(points));
  }
  return NumberTracks(StitchSegments(std::move(segments), rig, options));
}

}  // namespace swarmtrack
