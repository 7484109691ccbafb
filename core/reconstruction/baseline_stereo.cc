#include "core/reconstruction/baseline_stereo.h"

#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"
#include "core/geometry/epipolar.h"
#include "core/geometry/triangulation.h"

#include <algorithm>

namespace swarmtrack {
namespace {

// The longest run of frames that both tracks have and neither has used.
bool LongestFreeRun(const ImageTrack& a, const std::vector<char>& used_a, const ImageTrack& b,
                    const std::vector<char>& used_b, FrameIndex* first, FrameIndex* last) {
  const FrameIndex begin = std::max(a.first, b.first);
  const FrameIndex end = std::min(a.last(), b.last());
  int best_length = 0;
  int run_length = 0;
  for (FrameIndex f = begin; f <= end; ++f) {
    if (used_a[f - a.first] || used_b[f - b.first]) {
      run_length = 0;
      continue;
    }
    ++run_length;
    if (run_length > best_length) {
      best_length = run_length;
      *last = f;
      *first = f - run_length + 1;
    }
  }
  return best_length > 0;
}

}  // namespace

void RequireMetricRig(const StereoRig& rig, const std::string& method) {
  if (!rig.HasMetric()) {
    throw Error(ErrorCode::kInvalidArgument,
                method + " reconstructs in 3D and needs a metric rig, not a weak calibration");
  }
}

void ThrowIfStopped(const StopToken& stop, const std::string& method) {
  if (stop.StopRequested()) throw Error(ErrorCode::kCancelled, method + " was stopped");
}

std::vector<std::vector<Eigen::Vector3d>> DetectionPoints(const DetectionSequence& detections) {
  std::vector<std::vector<Eigen::Vector3d>> points(detections.frames.size());
  for (size_t f = 0; f < detections.frames.size(); ++f) {
    for (const Detection& d : detections.frames[f]) points[f].emplace_back(d.x, d.y, 0.0);
  }
  return points;
}

std::vector<ImageTrack> ToImageTracks(const std::vector<GoaTrack>& tracks, const Camera& camera) {
  std::vector<ImageTrack> result;
  result.reserve(tracks.size());
  for (const GoaTrack& track : tracks) {
    ImageTrack image_track;
    image_track.first = track.front().frame;
    for (const GoaPoint& p : track) {
      ST_CHECK(p.frame == image_track.first + image_track.size(), "GOA tracks are contiguous");
      const Eigen::Vector2d pixel = p.position.head<2>();
      image_track.pixels.push_back(pixel);
      image_track.ideal.push_back(camera.UndistortPixel(pixel));
      image_track.indices.push_back(p.index);
    }
    result.push_back(std::move(image_track));
  }
  return result;
}

std::vector<ImageTrackPair> MatchImageTracks(const std::vector<ImageTrack>& left,
                                             const std::vector<ImageTrack>& right,
                                             const StereoRig& rig, double gate_px, int min_overlap,
                                             int rounds) {
  FrameIndex frames = 0;
  for (const ImageTrack& t : right) frames = std::max(frames, t.last() + 1);
  std::vector<std::vector<int>> right_at(frames);
  for (int j = 0; j < static_cast<int>(right.size()); ++j) {
    for (FrameIndex f = right[j].first; f <= right[j].last(); ++f) right_at[f].push_back(j);
  }
  std::vector<std::vector<char>> used_left(left.size()), used_right(right.size());
  for (size_t i = 0; i < left.size(); ++i) used_left[i].assign(left[i].size(), 0);
  for (size_t j = 0; j < right.size(); ++j) used_right[j].assign(right[j].size(), 0);

  std::vector<ImageTrackPair> pairs;
  std::vector<int> seen(right.size(), -1);  // seen[j] == i: j already tried for i
  AssignmentSolver solver;
  for (int round = 0; round < rounds; ++round) {
    std::vector<ImageTrackPair> candidates;
    AssignmentProblem problem(static_cast<int>(left.size()), static_cast<int>(right.size()));
    for (int i = 0; i < static_cast<int>(left.size()); ++i) {
      const ImageTrack& a = left[i];
      problem.SetMissCost(i, gate_px);
      for (FrameIndex f = a.first; f <= std::min(a.last(), frames - 1); ++f) {
        for (int j : right_at[f]) {
          if (seen[j] == i) continue;
          seen[j] = i;
          const ImageTrack& b = right[j];
          ImageTrackPair pair{i, j, 0, 0, 0.0};
          if (!LongestFreeRun(a, used_left[i], b, used_right[j], &pair.first, &pair.last)) {
            continue;
          }
          const int length = pair.last - pair.first + 1;
          if (length < min_overlap) continue;
          // Stop summing once the mean can no longer get below the gate.
          const double budget = gate_px * length;
          double sum = 0;
          for (FrameIndex g = pair.first; g <= pair.last && sum < budget; ++g) {
            sum += PairingCostIdeal(rig.F, a.ideal[g - a.first], b.ideal[g - b.first]);
          }
          if (sum >= budget) continue;
          pair.cost = sum / length;
          problem.AddCandidate(i, j, pair.cost);
          candidates.push_back(pair);
        }
      }
    }
    if (candidates.empty()) break;
    const auto assignment = solver.Solve(problem);
    ST_CHECK(assignment.has_value(), "every left track has a miss option");
    int accepted = 0;
    for (const ImageTrackPair& pair : candidates) {
      if (assignment->row_to_col[pair.left] != pair.right) continue;
      for (FrameIndex f = pair.first; f <= pair.last; ++f) {
        used_left[pair.left][f - left[pair.left].first] = 1;
        used_right[pair.right][f - right[pair.right].first] = 1;
      }
      pairs.push_back(pair);
      ++accepted;
    }
    std::fill(seen.begin(), seen.end(), -1);
    if (accepted == 0) break;
  }
  return pairs;
}

std::vector<TrackPoint> TriangulatePair(const ImageTrack& left, const ImageTrack& right,
                                        FrameIndex first, FrameIndex last, const StereoRig& rig) {
  std::vector<TrackPoint> points;
  for (FrameIndex f = first; f <= last; ++f) {
    const int a = f - left.first;
    const int b = f - right.first;
    const Triangulation triangulation = Triangulate(rig, left.pixels[a], right.pixels[b]);
    if (!triangulation.ok || triangulation.behind_camera) continue;
    TrackPoint p;
    p.frame = f;
    p.position = triangulation.point;
    p.left = left.pixels[a];
    p.right = right.pixels[b];
    p.left_index = left.indices[a];
    p.right_index = right.indices[b];
    if (p.left_index < 0 || p.right_index < 0) p.flags |= kFlagInterpolated;
    points.push_back(p);
  }
  return points;
}

TrackSet NumberTracks(std::vector<std::vector<TrackPoint>> tracks) {
  tracks.erase(std::remove_if(tracks.begin(), tracks.end(),
                              [](const std::vector<TrackPoint>& t) { return t.empty(); }),
               tracks.end());
  std::stable_sort(tracks.begin(), tracks.end(),
                   [](const std::vector<TrackPoint>& a, const std::vector<TrackPoint>& b) {
                     return a.front().frame < b.front().frame;
                   });
  TrackSet set;
  for (size_t i = 0; i < tracks.size(); ++i) {
    Track track;
    track.id = static_cast<TrackId>(i);
    track.points = std::move(tracks[i]);
    set.Add(std::move(track));
  }
  return set;
}

}  // namespace swarmtrack
