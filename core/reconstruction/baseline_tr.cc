#include "core/base/error.h"
#include "core/io/csv.h"
#include "core/reconstruction/baseline_stereo.h"
#include "core/reconstruction/baselines.h"

#include <cmath>

namespace swarmtrack {

GoaOptions ImagePlaneGoaOptions() {
  GoaOptions options;
  options.max_displacement = 25.0;  // px per frame: 0.035 m/frame seen from 2.2 m
  options.max_cost = 0.3;
  return options;
}

std::vector<std::string> TrOptions::Validate() const {
  std::vector<std::string> problems;
  for (const std::string& problem : tracker.Validate()) problems.push_back("tracker." + problem);
  if (!(std::isfinite(track_gate_px) && track_gate_px > 0)) {
    problems.push_back("track_gate_px must be positive, got " + FormatDouble(track_gate_px));
  }
  if (min_overlap < 1) {
    problems.push_back("min_overlap must be >= 1, got " + std::to_string(min_overlap));
  }
  return problems;
}

TrackSet ReconstructTr(const DetectionSequence& left, const DetectionSequence& right,
                       const StereoRig& rig, const TrOptions& options, const StopToken& stop) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, "TR: " + problems.front());
  RequireMetricRig(rig, "TR");
  const std::vector<ImageTrack> left_tracks =
      ToImageTracks(TrackGoa(DetectionPoints(left), options.tracker, stop), rig.left);
  const std::vector<ImageTrack> right_tracks =
      ToImageTracks(TrackGoa(DetectionPoints(right), options.tracker, stop), rig.right);
  ThrowIfStopped(stop, "TR");
  // One round: each 2D track is matched over its whole overlap, or not at all.
  const std::vector<ImageTrackPair> pairs = MatchImageTracks(
      left_tracks, right_tracks, rig, options.track_gate_px, options.min_overlap, 1);
  std::vector<std::vector<TrackPoint>> tracks;
  for (const ImageTrackPair& pair : pairs) {
    ThrowIfStopped(stop, "TR");
    tracks.push_back(TriangulatePair(left_tracks[pair.left], right_tracks[pair.right], pair.first,
                                     pair.last, rig));
  }
  return NumberTracks(std::move(tracks));
}

}  // namespace swarmtrack
