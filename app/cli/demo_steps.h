#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/tracks/track_set.h"

namespace swarmtrack::cli {

// The joint reconstruction of the demo with default options, in its own
// translation unit: core/io/video_source.h and core/reconstruction/
// frame_source.h both declare a swarmtrack::FrameSource, so one file cannot
// include both. Sets the frame rate of the reconstruction; throws
// swarmtrack::Error when it fails.
TrackSet ReconstructDemo(const StereoRig& rig, const DetectionSequence& left,
                         const DetectionSequence& right, double* frames_per_second);

}  // namespace swarmtrack::cli
