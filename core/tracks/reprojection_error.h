#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

namespace swarmtrack {

// Mean distance in pixels between the 3D point's projections and the image
// positions it was made from, over the cameras that have one; NaN when the
// point has no 3D position or no image position.
double PointReprojectionError(const TrackPoint& point, const StereoRig& rig);

// Mean of PointReprojectionError over the points where it is known; NaN when
// it is known nowhere or the rig is weak (F only: no projection).
double MeanReprojectionError(const Track& track, const StereoRig& rig);

}  // namespace swarmtrack
