#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/tracks/track_set.h"

namespace swarmtrack::cli {

// The joint reconstruction of the demo with default options. Sets the frame
// rate of the reconstruction; throws swarmtrack::Error when it fails.
TrackSet ReconstructDemo(const StereoRig& rig, const DetectionSequence& left,
                         const DetectionSequence& right, double* frames_per_second);

}  // namespace swarmtrack::cli
