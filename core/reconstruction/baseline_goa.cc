#include "core/reconstruction/baseline_goa.h"

#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"
#include "core/io/csv.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmtrack {
namespace {

struct ActiveTrack {
  int output = 0;             // index into the result
  Eigen::Vector3d last;       // last observed position
  FrameIndex last_frame = 0;  // frame of `last`
  Eigen::Vector3d step;       // last observed step per frame
  bool has_step = false;      // false until the second point
};

}  // namespace

std::vector<std::string> GoaOptions::Validate() const {
  std::vector<std::string> problems;
  if (!(std::isfinite(max_displacement) && max_displacement > 0)) {
    problems.push_back("max_displacement must be positive, got " + FormatDouble(max_displacement));
  }
  if (!(std::isfinite(max_cost) && max_cost > 0 && max_cost <= 1)) {
    problems.push_back("max_cost must be in (0, 1], got " + FormatDouble(max_cost));
  }
  if (!(direction_weight >= 0 && direction_weight <= 1)) {
    problems.push_back("direction_weight must be in [0, 1], got " + FormatDouble(direction_weight));
  }
  if (max_missed_frames < 0) {
    problems.push_back("max_missed_frames must be >= 0, got " + std::to_string(max_missed_frames));
  }
  if (min_observed < 1) {
    problems.push_back("min_observed must be >= 1, got " + std::to_string(min_observed));
  }
  return problems;
}

double SmoothMotionCost(const Eigen::Vector3d& previous_step, const Eigen::Vector3d& next_step,
                        double direction_weight) {
  const double a = previous_step.norm();
  const double b = next_step.norm();
  if (a + b == 0) return 0;
  // A zero step has no direction: count it as a right angle.
  const double cosine = (a > 0 && b > 0) ? previous_step.dot(next_step) / (a * b) : 0.0;
  const double direction = 1.0 - cosine;  // in [0, 2]
  const double speed = 1.0 - 2.0 * std::sqrt(a * b) / (a + b);
  return direction_weight * 0.5 * direction + (1.0 - direction_weight) * speed;
}

std::vector<GoaTrack> TrackGoa(const std::vector<std::vector<Eigen::Vector3d>>& points_per_frame,
                               const GoaOptions& options, const StopToken& stop) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    throw Error(ErrorCode::kInvalidArgument, "GOA tracker: " + problems.front());
  }
  std::vector<GoaTrack> tracks;
  std::vector<int> observed_count;
  std::vector<ActiveTrack> active;
  AssignmentSolver solver;
  AssignmentProblem problem;

  for (FrameIndex frame = 0; frame < static_cast<FrameIndex>(points_per_frame.size()); ++frame) {
    if (stop.StopRequested()) throw Error(ErrorCode::kCancelled, "GOA tracking was stopped");
    const auto& points = points_per_frame[frame];
    const int num_points = static_cast<int>(points.size());
    // End tracks that have been missing too long.
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](const ActiveTrack& t) {
                                  return frame - t.last_frame > options.max_missed_frames + 1;
                                }),
                 active.end());

    // Points sorted by x, to find those within reach of a track quickly.
    std::vector<int> by_x(num_points);
    std::iota(by_x.begin(), by_x.end(), 0);
    std::sort(by_x.begin(), by_x.end(), [&](int a, int b) {
      return points[a].x() < points[b].x() || (points[a].x() == points[b].x() && a < b);
    });

    const int rows = static_cast<int>(active.size());
    problem.Reset(rows, num_points);
    for (int row = 0; row < rows; ++row) {
      const ActiveTrack& track = active[row];
      const int frames_ahead = frame - track.last_frame;
      const double reach = options.max_displacement * frames_ahead;
      const auto begin = std::lower_bound(by_x.begin(), by_x.end(), track.last.x() - reach,
                                          [&](int i, double x) { return points[i].x() < x; });
      for (auto it = begin; it != by_x.end() && points[*it].x() <= track.last.x() + reach; ++it) {
        const Eigen::Vector3d step = (points[*it] - track.last) / frames_ahead;
        const double length = step.norm();
        if (length > options.max_displacement) continue;
        // Until a track has a direction, GOA links by proximity alone.
        const double cost = track.has_step
                                ? SmoothMotionCost(track.step, step, options.direction_weight)
                                : options.max_cost * length / options.max_displacement;
        if (cost < options.max_cost) problem.AddCandidate(row, *it, cost);
      }
      problem.SetMissCost(row, options.max_cost);
    }
    std::vector<char> taken(num_points, 0);
    if (rows > 0 && num_points > 0) {
      const auto assignment = solver.Solve(problem);
      ST_CHECK(assignment.has_value(), "every GOA row has a miss option");
      for (int row = 0; row < rows; ++row) {
        const int point = assignment->row_to_col[row];
        if (point < 0) continue;
        ActiveTrack& track = active[row];
        GoaTrack& output = tracks[track.output];
        const int frames_ahead = frame - track.last_frame;
        const Eigen::Vector3d step = (points[point] - track.last) / frames_ahead;
        for (int k = 1; k < frames_ahead; ++k) {
          output.push_back({track.last_frame + k, track.last + step * k, -1});
        }
        output.push_back({frame, points[point], point});
        track.last = points[point];
        track.last_frame = frame;
        track.step = step;
        track.has_step = true;
        ++observed_count[track.output];
        taken[point] = 1;
      }
    }
    // Every point left over starts a track.
    for (int point = 0; point < num_points; ++point) {
      if (taken[point]) continue;
      ActiveTrack track;
      track.output = static_cast<int>(tracks.size());
      track.last = points[point];
      track.last_frame = frame;
      track.step = Eigen::Vector3d::Zero();
      active.push_back(track);
      tracks.push_back({{frame, points[point], point}});
      observed_count.push_back(1);
    }
  }

  std::vector<GoaTrack> kept;
  for (size_t i = 0; i < tracks.size(); ++i) {
    if (observed_count[i] >= options.min_observed) kept.push_back(std::move(tracks[i]));
  }
  return kept;
}

}  // namespace swarmtrack
