#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"
#include "core/geometry/epipolar.h"
#include "core/geometry/triangulation.h"
#include "core/io/csv.h"
#include "core/reconstruction/baseline_stereo.h"
#include "core/reconstruction/baselines.h"

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

// A triangulated stereo match of one frame.
struct StereoMatch {
  int left = -1;
  int right = -1;
  Eigen::Vector3d point;
};

// The frame's stereo matches: linear assignment on the pairing cost.
std::vector<StereoMatch> MatchFrame(const std::vector<Detection>& left,
                                    const std::vector<Detection>& right, const StereoRig& rig,
                                    const RtOptions& options, AssignmentSolver* solver) {
  std::vector<Eigen::Vector2d> right_ideal;
  right_ideal.reserve(right.size());
  for (const Detection& d : right) right_ideal.push_back(rig.right.UndistortPixel({d.x, d.y}));
  AssignmentProblem problem(static_cast<int>(left.size()), static_cast<int>(right.size()));
  for (int i = 0; i < static_cast<int>(left.size()); ++i) {
    const Eigen::Vector2d ideal = rig.left.UndistortPixel({left[i].x, left[i].y});
    for (int j = 0; j < static_cast<int>(right.size()); ++j) {
      const double cost = PairingCostIdeal(rig.F, ideal, right_ideal[j]);
      if (cost < options.epipolar_gate_px) problem.AddCandidate(i, j, cost);
    }
    problem.SetMissCost(i, options.epipolar_gate_px);
  }
  std::vector<StereoMatch> matches;
  if (left.empty() || right.empty()) return matches;
  const auto assignment = solver->Solve(problem);
  ST_CHECK(assignment.has_value(), "every left detection has a miss option");
  for (int i = 0; i < static_cast<int>(left.size()); ++i) {
    const int j = assignment->row_to_col[i];
    if (j < 0) continue;
    const Triangulation t = Triangulate(rig, {left[i].x, left[i].y}, {right[j].x, right[j].y});
    if (!t.ok || t.behind_camera ||
        std::max(t.left_error_px, t.right_error_px) > options.max_reprojection_px) {
      continue;
    }
    matches.push_back({i, j, t.point});
  }
  return matches;
}

}  // namespace

std::vector<std::string> RtOptions::Validate() const {
  std::vector<std::string> problems;
  if (!(std::isfinite(epipolar_gate_px) && epipolar_gate_px > 0)) {
    problems.push_back("epipolar_gate_px must be positive, got " + FormatDouble(epipolar_gate_px));
  }
  if (!(std::isfinite(max_reprojection_px) && max_reprojection_px > 0)) {
    problems.push_back("max_reprojection_px must be positive, got " +
                       FormatDouble(max_reprojection_px));
  }
  for (const std::string& problem : tracker.Validate()) problems.push_back("tracker." + problem);
  return problems;
}

TrackSet ReconstructRt(const DetectionSequence& left, const DetectionSequence& right,
                       const StereoRig& rig, const RtOptions& options, const StopToken& stop) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, "RT: " + problems.front());
  RequireMetricRig(rig, "RT");
  const size_t frames = std::max(left.frames.size(), right.frames.size());
  static const std::vector<Detection> kNone;
  std::vector<std::vector<StereoMatch>> matches(frames);
  std::vector<std::vector<Eigen::Vector3d>> points(frames);
  AssignmentSolver solver;
  for (size_t f = 0; f < frames; ++f) {
    ThrowIfStopped(stop, "RT");
    matches[f] =
        MatchFrame(f < left.frames.size() ? left.frames[f] : kNone,
                   f < right.frames.size() ? right.frames[f] : kNone, rig, options, &solver);
    for (const StereoMatch& m : matches[f]) points[f].push_back(m.point);
  }

  std::vector<std::vector<TrackPoint>> tracks;
  for (const GoaTrack& goa : TrackGoa(points, options.tracker, stop)) {
    std::vector<TrackPoint> track;
    for (const GoaPoint& g : goa) {
      TrackPoint p;
      p.frame = g.frame;
      p.position = g.position;
      if (g.index >= 0) {
        const StereoMatch& m = matches[g.frame][g.index];
        const Detection& l = left.frames[g.frame][m.left];
        const Detection& r = right.frames[g.frame][m.right];
        p.left = Eigen::Vector2d(l.x, l.y);
        p.right = Eigen::Vector2d(r.x, r.y);
        p.left_index = m.left;
        p.right_index = m.right;
      } else {
        p.left = rig.left.Project(g.position);
        p.right = rig.right.Project(g.position);
        p.flags |= kFlagInterpolated;
      }
      track.push_back(p);
    }
    tracks.push_back(std::move(track));
  }
  return NumberTracks(std::move(tracks));
}

}  // namespace swarmtrack
