#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace swarmtrack {

// How a simulated image is drawn (docs/benchmark-protocol.md, "--render").
struct RenderOptions {
  double background_level = 200;  // gray level of the bright background, 0..255
  double object_level = 40;       // gray level of a fully covered object pixel, 0..255
  double noise_sigma = 2;         // Gaussian sensor noise, gray levels
  int coverage_samples = 16;      // sub-columns per pixel for the disc area coverage

  std::vector<std::string> Validate() const;
};

// The swarm scenario of docs/benchmark-protocol.md. The defaults are the
// protocol's fixed values; the experiments vary objects, speed and smoothness.
struct SimulationOptions {
  int num_objects = 50;           // N, objects in the cube [0,1]^3
  double speed = 0.02;            // v, metres per frame (paper: 0.01 .. 0.05)
  double smoothness = 0.7;        // theta in [0,1]; 1 = straight lines
  int frames = 100;               // sequence length
  int64_t seed = 1;               // same seed, same scenario, on every machine
  double object_radius = 0.005;   // sphere radius, metres
  double noise_px = 1.0;          // detection noise sigma, pixels, per axis
  double blob_diameter_px = 5.0;  // projected centres closer than this merge
  double miss_fraction = 0;       // probability that a detection is dropped
  double clutter_per_frame = 0;   // mean number of false detections per frame and camera

  // Correlated misses (an object hidden behind another, or too faint, for a
  // while): per camera, a visible object starts a hidden spell with this
  // probability per frame; a spell lasts a number of frames drawn uniformly
  // from [hide_min_frames, hide_max_frames]. 0 = never.
  double hide_rate = 0;
  int hide_min_frames = 2;
  int hide_max_frames = 8;
  // Objects whose projected centre lies within this many pixels of the image
  // edge are not detected (a disc cut by the edge is too small). 0 = none.
  double border_miss_px = 0;

  // Manoeuvres (fly-like saccades): per frame, an object not already turning
  // starts a turn with this probability. The turn rotates its direction by an
  // angle drawn from [saccade_min_deg, saccade_max_deg] about a random axis
  // perpendicular to it, in equal steps over a number of frames drawn from
  // [saccade_min_frames, saccade_max_frames]; at its start the object's
  // cruise speed becomes v times a factor drawn from
  // [saccade_min_speed_ratio, saccade_max_speed_ratio]. 0 = never.
  double saccade_rate = 0;
  double saccade_min_deg = 60;
  double saccade_max_deg = 120;
  int saccade_min_frames = 5;
  int saccade_max_frames = 5;
  double saccade_min_speed_ratio = 1;
  double saccade_max_speed_ratio = 1;
  // Heterogeneous speeds: each object's cruise speed is v times a factor
  // drawn uniformly from [1 - speed_spread, 1 + speed_spread]; its speed
  // wanders around that cruise speed as the protocol's does around v.
  double speed_spread = 0;

  bool render = false;           // also draw the PNG frames
  RenderOptions render_options;  // how frames are drawn when render is set

  std::vector<std::string> Validate() const;
};

// One object at one frame.
struct ObjectState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // world, inside [0,1]^3
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit n_t, after any bounce
  double speed = 0;                                      // v_t, metres per frame
  double cruise_speed = 0;  // the speed v_t wanders around (v, unless spread or a saccade set it)
  bool bounced = false;     // a wall reflected the step that led to this frame
  bool turning = false;     // a saccade turned the direction in the step that led to this frame
};

// What happened in one camera over the whole sequence.
struct CameraSimulationCounts {
  int64_t visible = 0;            // (object, frame) pairs with the centre in the image
  int64_t detections = 0;         // rows written, clutter included
  int64_t merged_detections = 0;  // blobs of two or more objects (before misses)
  int64_t objects_in_merges = 0;  // visible objects in those blobs
  int64_t missed = 0;             // blobs dropped by miss_fraction
  int64_t hidden = 0;             // (object, frame) pairs not detected: hidden spell or border
  int64_t clutter = 0;            // false detections added
};

struct SimulationResult {
  StereoRig rig;                                 // cameras the detections come from
  std::vector<std::vector<ObjectState>> states;  // states[frame][object]
  DetectionSequence left, right;                 // noisy detections, frames.size() == frames
  // Ground truth: one track per maximal run of frames in which an object is
  // visible in both cameras, ids 0, 1, ... in (first frame, object) order,
  // label "object_<index>". Points carry the true position, the noise-free
  // projections and the index of the detection that shows the object (-1
  // when that detection was dropped). Track i shows truth_objects[i].
  TrackSet truth;
  std::vector<int> truth_objects;  // object index per truth track, in track order
  CameraSimulationCounts left_counts, right_counts;
};

// Runs the scenario on the protocol rig (MakeProtocolRig()). Throws
// Error(kInvalidArgument) with the Validate() problems when options are bad.
SimulationResult Simulate(const SimulationOptions& options);
// Same, on any metric rig (the protocol's visibility rule applies).
SimulationResult Simulate(const SimulationOptions& options, const StereoRig& rig);

// Whether a world point is seen by a camera: in front, centre inside the image.
bool IsVisible(const Camera& camera, const Eigen::Vector3d& world);

}  // namespace swarmtrack
