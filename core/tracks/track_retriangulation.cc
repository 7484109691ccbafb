#include "core/tracks/track_retriangulation.h"

#include "core/geometry/triangulation.h"

namespace swarmtrack {

Retriangulation RetriangulateTracks(const TrackSet& tracks, const StereoRig& rig) {
  Retriangulation result;
  result.tracks = tracks;
  const bool metric = rig.HasMetric();
  for (const Track& track : tracks.tracks()) {
    Track* moved = result.tracks.Find(track.id);
    for (TrackPoint& point : moved->points) {
      if (!point.HasLeft() || !point.HasRight()) {
        ++result.kept;
        continue;
      }
      point.position = Eigen::Vector3d::Constant(Triangulation::kNaN);
      if (metric) {
        const Triangulation triangulation = Triangulate(rig, point.left, point.right);
        if (triangulation.ok && !triangulation.behind_camera) {
          point.position = triangulation.point;
          ++result.triangulated;
          continue;
        }
      }
      ++result.failed;
    }
  }
  return result;
}

}  // namespace swarmtrack
