#include "core/simulation/simulator.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"
#include "core/simulation/random.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmtrack {
namespace {

// Independent random streams, so that e.g. adding clutter leaves the motion
// and the detection noise of a seed unchanged.
enum Stream : uint64_t {
  kMotionStream = 1,
  kNoiseStream = 10,    // + view
  kMissStream = 20,     // + view
  kClutterStream = 30,  // + view
  kHideStream = 40,     // + view
  kManoeuvreStream = 50,
  kSpeedStream = 60,
};

void Require(bool ok, const std::string& problem, std::vector<std::string>* problems) {
  if (!ok) problems->push_back(problem);
}

std::string Text(double value) {
  std::string text = std::to_string(value);
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

// A whole number drawn uniformly from [low, high].
int UniformInt(Random& random, int low, int high) {
  return low + static_cast<int>(random.UniformIndex(static_cast<uint64_t>(high - low) + 1));
}

// Union-find over the visible objects of one image.
class DisjointSets {
 public:
  explicit DisjointSets(size_t count) : parent_(count) {
    std::iota(parent_.begin(), parent_.end(), size_t{0});
  }
  size_t Find(size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  // Keeps the smaller index as the root, so roots are each cluster's first member.
  void Join(size_t a, size_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<size_t> parent_;
};

// Makes one camera's detections in one frame and records, per object, the
// index of the detection that shows it (-1: not visible or dropped).
class DetectionMaker {
 public:
  DetectionMaker(const SimulationOptions& options, const Camera& camera, int view)
      : options_(options),
        camera_(camera),
        noise_(StreamSeed(static_cast<uint64_t>(options.seed), kNoiseStream + view)),
        miss_(StreamSeed(static_cast<uint64_t>(options.seed), kMissStream + view)),
        clutter_(StreamSeed(static_cast<uint64_t>(options.seed), kClutterStream + view)),
        hide_(StreamSeed(static_cast<uint64_t>(options.seed), kHideStream + view)) {}

  // projections[i] is object i's noise-free projection; visible[i] says
  // whether it is in the image.
  std::vector<Detection> Make(const std::vector<Eigen::Vector2d>& projections,
                              const std::vector<char>& visible, std::vector<int>* detection_of,
                              CameraSimulationCounts* counts) {
    const size_t n = projections.size();
    detection_of->assign(n, -1);
    std::vector<size_t> members;  // visible objects that can be detected, ascending
    if (hidden_until_.size() < n) hidden_until_.resize(n, 0);
    for (size_t i = 0; i < n; ++i) {
      if (!visible[i]) continue;
      ++counts->visible;
      if (Undetectable(i, projections[i])) {
        ++counts->hidden;
        continue;
      }
      members.push_back(i);
    }
    ++frame_;

    // Single-linkage clusters of noise-free centres closer than one blob
    // diameter: overlapping blobs form one connected dark region. Sweep in x.
    const double diameter = options_.blob_diameter_px;
    std::vector<size_t> by_x(members.size());
    std::iota(by_x.begin(), by_x.end(), size_t{0});
    std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) {
      return projections[members[a]].x() < projections[members[b]].x();
    });
    DisjointSets sets(members.size());
    for (size_t a = 0; a < by_x.size(); ++a) {
      const Eigen::Vector2d& p = projections[members[by_x[a]]];
      for (size_t b = a + 1; b < by_x.size(); ++b) {
        const Eigen::Vector2d& q = projections[members[by_x[b]]];
        if (q.x() - p.x() >= diameter) break;
        if ((q - p).norm() < diameter) sets.Join(by_x[a], by_x[b]);
      }
    }

    // One candidate per cluster, in order of its first object; every cluster
    // draws its noise and its miss decision, so miss_fraction does not change
    // the noise of the detections that remain.
    struct Candidate {
      Detection detection;
      int cluster = -1;  // index into cluster_members, -1 for clutter
    };
    std::vector<Candidate> candidates;
    std::vector<std::vector<size_t>> cluster_members;
    std::vector<int> cluster_of_root(members.size(), -1);
    for (size_t m = 0; m < members.size(); ++m) {
      const size_t root = sets.Find(m);
      if (cluster_of_root[root] < 0) {
        cluster_of_root[root] = static_cast<int>(cluster_members.size());
        cluster_members.emplace_back();
      }
      cluster_members[cluster_of_root[root]].push_back(members[m]);
    }
    for (size_t c = 0; c < cluster_members.size(); ++c) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (size_t object : cluster_members[c]) mean += projections[object];
      mean /= static_cast<double>(cluster_members[c].size());
      Detection detection;
      detection.x = mean.x() + options_.noise_px * noise_.Normal();
      detection.y = mean.y() + options_.noise_px * noise_.Normal();
      detection.merged = cluster_members[c].size() > 1;
      if (detection.merged) {
        ++counts->merged_detections;
        counts->objects_in_merges += static_cast<int64_t>(cluster_members[c].size());
      }
      if (miss_.Uniform() < options_.miss_fraction) {
        ++counts->missed;
        continue;
      }
      candidates.push_back({detection, static_cast<int>(c)});
    }
    const int64_t clutter = clutter_.Poisson(options_.clutter_per_frame);
    for (int64_t k = 0; k < clutter; ++k) {
      Detection detection;
      detection.x = clutter_.Uniform(-0.5, camera_.width - 0.5);
      detection.y = clutter_.Uniform(-0.5, camera_.height - 0.5);
      candidates.push_back({detection, -1});
    }
    counts->clutter += clutter;

    // Raster order, as a blob detector reports them: the index must not
    // reveal the object's identity.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      if (a.detection.y != b.detection.y) return a.detection.y < b.detection.y;
      if (a.detection.x != b.detection.x) return a.detection.x < b.detection.x;
      return a.cluster < b.cluster;
    });
    std::vector<Detection> detections;
    detections.reserve(candidates.size());
    for (const Candidate& candidate : candidates) {
      if (candidate.cluster >= 0) {
        for (size_t object : cluster_members[candidate.cluster]) {
          (*detection_of)[object] = static_cast<int>(detections.size());
        }
      }
      detections.push_back(candidate.detection);
    }
    counts->detections += static_cast<int64_t>(detections.size());
    return detections;
  }

 private:
  // A visible object that this camera does not detect now: on the image's
  // edge, or in a hidden spell (which it may start now).
  bool Undetectable(size_t object, const Eigen::Vector2d& projection) {
    const double margin = options_.border_miss_px;
    if (margin > 0 &&
        (projection.x() < margin - 0.5 || projection.x() > camera_.width - 0.5 - margin ||
         projection.y() < margin - 0.5 || projection.y() > camera_.height - 0.5 - margin)) {
      return true;
    }
    if (options_.hide_rate <= 0) return false;
    if (frame_ < hidden_until_[object]) return true;
    if (hide_.Uniform() >= options_.hide_rate) return false;
    hidden_until_[object] =
        frame_ + UniformInt(hide_, options_.hide_min_frames, options_.hide_max_frames);
    return true;
  }

  const SimulationOptions& options_;
  const Camera& camera_;
  Random noise_;
  Random miss_;
  Random clutter_;
  Random hide_;
  int64_t frame_ = 0;                  // frames made so far
  std::vector<int64_t> hidden_until_;  // per object: first frame after its hidden spell
};

Eigen::Vector3d RandomUnitVector(Random& random) {
  while (true) {
    const Eigen::Vector3d v(random.Normal(), random.Normal(), random.Normal());
    const double norm = v.norm();
    if (norm > 1e-9) return v / norm;
  }
}

// An object's manoeuvres: its own cruise speed, and a saccade in progress,
// which turns the direction by `step_radians` about `axis` for `frames_left`
// more frames.
struct Turn {
  double base_speed = 0;  // v, or the object's share of a speed spread
  int frames_left = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double step_radians = 0;
};

// Starts a saccade with probability saccade_rate (never during one).
void MaybeStartTurn(const SimulationOptions& options, Random& random, ObjectState* state,
                    Turn* turn) {
  if (options.saccade_rate <= 0 || turn->frames_left > 0) return;
  if (random.Uniform() >= options.saccade_rate) return;
  constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;
  const double angle =
      random.Uniform(options.saccade_min_deg, options.saccade_max_deg) * kRadiansPerDegree;
  turn->frames_left = UniformInt(random, options.saccade_min_frames, options.saccade_max_frames);
  turn->step_radians = angle / turn->frames_left;
  Eigen::Vector3d axis;
  do {
    axis = RandomUnitVector(random).cross(state->direction);
  } while (axis.norm() < 1e-6);
  turn->axis = axis.normalized();
  state->cruise_speed = turn->base_speed * random.Uniform(options.saccade_min_speed_ratio,
                                                          options.saccade_max_speed_ratio);
}

// Advances one object by one frame (benchmark-protocol.md, "Motion"), with
// the turn of a saccade in progress on top.
void Step(const SimulationOptions& options, Random& random, ObjectState* state, Turn* turn) {
  const double theta = options.smoothness;
  const Eigen::Vector3d dn(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1));
  const Eigen::Vector3d blended = theta * state->direction + (1 - theta) * dn;
  const double norm = blended.norm();
  // A zero blend (theta = 0 and dn = 0) has no direction: keep the old one.
  if (norm > 0) state->direction = blended / norm;
  const double v = state->cruise_speed;
  double speed = state->speed;
  state->turning = turn->frames_left > 0;
  if (state->turning) {
    // Rodrigues' rotation about the turn's axis, kept perpendicular to the direction.
    const Eigen::Vector3d& n = state->direction;
    Eigen::Vector3d axis = turn->axis - turn->axis.dot(n) * n;
    if (axis.norm() > 1e-6) turn->axis = axis.normalized();
    const double c = std::cos(turn->step_radians);
    const double s = std::sin(turn->step_radians);
    state->direction = (c * n + s * turn->axis.cross(n)).normalized();
    speed += (v - speed) / turn->frames_left;  // reach the new cruise speed by the turn's end
    --turn->frames_left;
  }
  state->speed = std::clamp(speed + random.Normal(0, 0.05 * v), 0.5 * v, 1.5 * v);
  state->position += state->speed * state->direction;
  state->bounced = false;
  for (int axis = 0; axis < 3; ++axis) {
    double& x = state->position[axis];
    while (x < 0 || x > 1) {
      x = x < 0 ? -x : 2 - x;
      state->direction[axis] = -state->direction[axis];
      state->bounced = true;
    }
  }
}

std::vector<std::vector<ObjectState>> SimulateMotion(const SimulationOptions& options) {
  Random random(StreamSeed(static_cast<uint64_t>(options.seed), kMotionStream));
  Random manoeuvres(StreamSeed(static_cast<uint64_t>(options.seed), kManoeuvreStream));
  Random speeds(StreamSeed(static_cast<uint64_t>(options.seed), kSpeedStream));
  std::vector<std::vector<ObjectState>> states(options.frames);
  std::vector<ObjectState>& first = states[0];
  first.resize(options.num_objects);
  for (ObjectState& state : first) {
    state.position = Eigen::Vector3d(random.Uniform(), random.Uniform(), random.Uniform());
    state.direction = RandomUnitVector(random);
    state.cruise_speed = options.speed;
    if (options.speed_spread > 0) {
      state.cruise_speed *= speeds.Uniform(1 - options.speed_spread, 1 + options.speed_spread);
    }
    state.speed = state.cruise_speed;
  }
  std::vector<Turn> turns(options.num_objects);
  for (int i = 0; i < options.num_objects; ++i) turns[i].base_speed = first[i].cruise_speed;
  for (int frame = 1; frame < options.frames; ++frame) {
    states[frame] = states[frame - 1];
    for (int i = 0; i < options.num_objects; ++i) {
      MaybeStartTurn(options, manoeuvres, &states[frame][i], &turns[i]);
      Step(options, random, &states[frame][i], &turns[i]);
    }
  }
  return states;
}

}  // namespace

std::vector<std::string> RenderOptions::Validate() const {
  std::vector<std::string> problems;
  Require(background_level >= 0 && background_level <= 255,
          "render background level must be in [0, 255], got " + Text(background_level), &problems);
  Require(object_level >= 0 && object_level <= 255,
          "render object level must be in [0, 255], got " + Text(object_level), &problems);
  Require(noise_sigma >= 0 && noise_sigma <= 100,
          "render noise sigma must be in [0, 100] gray levels, got " + Text(noise_sigma),
          &problems);
  Require(coverage_samples >= 1 && coverage_samples <= 256,
          "render coverage samples must be in [1, 256], got " + std::to_string(coverage_samples),
          &problems);
  return problems;
}

std::vector<std::string> SimulationOptions::Validate() const {
  std::vector<std::string> problems;
  Require(num_objects >= 1 && num_objects <= 1'000'000,
          "objects must be in [1, 1000000], got " + std::to_string(num_objects), &problems);
  Require(speed > 0 && speed <= 0.5,
          "speed must be in (0, 0.5] metres per frame, got " + Text(speed), &problems);
  Require(smoothness >= 0 && smoothness <= 1,
          "smoothness (theta) must be in [0, 1], got " + Text(smoothness), &problems);
  Require(frames >= 1 && frames <= kMaxFrameIndex + 1,
          "frames must be in [1, " + std::to_string(kMaxFrameIndex + 1) + "], got " +
              std::to_string(frames),
          &problems);
  Require(object_radius > 0 && object_radius <= 0.5,
          "object radius must be in (0, 0.5] metres, got " + Text(object_radius), &problems);
  Require(noise_px >= 0 && noise_px <= 100,
          "detection noise must be in [0, 100] pixels, got " + Text(noise_px), &problems);
  Require(blob_diameter_px >= 0 && blob_diameter_px <= 1000,
          "blob diameter must be in [0, 1000] pixels, got " + Text(blob_diameter_px), &problems);
  Require(miss_fraction >= 0 && miss_fraction < 1,
          "miss fraction must be in [0, 1), got " + Text(miss_fraction), &problems);
  Require(
      clutter_per_frame >= 0 && clutter_per_frame <= 10000,
      "clutter must be in [0, 10000] false detections per frame, got " + Text(clutter_per_frame),
      &problems);
  Require(hide_rate >= 0 && hide_rate <= 1,
          "hide rate must be in [0, 1] per frame, got " + Text(hide_rate), &problems);
  Require(hide_min_frames >= 1 && hide_min_frames <= hide_max_frames && hide_max_frames <= 100000,
          "hidden spells must last 1 <= min <= max <= 100000 frames, got " +
              std::to_string(hide_min_frames) + " to " + std::to_string(hide_max_frames),
          &problems);
  Require(border_miss_px >= 0 && border_miss_px <= 1000,
          "border miss must be in [0, 1000] pixels, got " + Text(border_miss_px), &problems);
  Require(saccade_rate >= 0 && saccade_rate <= 1,
          "saccade rate must be in [0, 1] per frame, got " + Text(saccade_rate), &problems);
  Require(saccade_min_deg >= 0 && saccade_min_deg <= saccade_max_deg && saccade_max_deg <= 180,
          "saccade angles must be 0 <= min <= max <= 180 degrees, got " + Text(saccade_min_deg) +
              " to " + Text(saccade_max_deg),
          &problems);
  Require(saccade_min_frames >= 1 && saccade_min_frames <= saccade_max_frames &&
              saccade_max_frames <= 1000,
          "saccades must last 1 <= min <= max <= 1000 frames, got " +
              std::to_string(saccade_min_frames) + " to " + std::to_string(saccade_max_frames),
          &problems);
  Require(saccade_min_speed_ratio > 0 && saccade_min_speed_ratio <= saccade_max_speed_ratio &&
              saccade_max_speed_ratio <= 10,
          "saccade speed ratios must be 0 < min <= max <= 10, got " +
              Text(saccade_min_speed_ratio) + " to " + Text(saccade_max_speed_ratio),
          &problems);
  Require(speed_spread >= 0 && speed_spread < 1,
          "speed spread must be in [0, 1), got " + Text(speed_spread), &problems);
  for (std::string& problem : render_options.Validate()) problems.push_back(std::move(problem));
  return problems;
}

bool IsVisible(const Camera& camera, const Eigen::Vector3d& world) {
  return camera.IsInFront(world) && camera.IsInImage(camera.Project(world));
}

SimulationResult Simulate(const SimulationOptions& options) {
  return Simulate(options, MakeProtocolRig());
}

SimulationResult Simulate(const SimulationOptions& options, const StereoRig& rig) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    std::string message = "invalid simulation options:";
    for (const std::string& problem : problems) message += "\n  " + problem;
    throw Error(ErrorCode::kInvalidArgument, message);
  }
  if (!rig.HasMetric()) {
    throw Error(ErrorCode::kInvalidArgument, "the simulator needs a metric rig, not F only");
  }

  SimulationResult result;
  result.rig = rig;
  result.states = SimulateMotion(options);

  const int n = options.num_objects;
  const Camera* cameras[2] = {&rig.left, &rig.right};
  DetectionSequence* sequences[2] = {&result.left, &result.right};
  CameraSimulationCounts* counts[2] = {&result.left_counts, &result.right_counts};
  DetectionMaker makers[2] = {DetectionMaker(options, rig.left, 0),
                              DetectionMaker(options, rig.right, 1)};
  result.left.frames.resize(options.frames);
  result.right.frames.resize(options.frames);

  // Ground truth, built frame by frame so memory does not grow with the
  // number of frames beyond the output itself: open[i] is object i's
  // current run, ids are given when a run opens.
  std::vector<Track> open(n);
  std::vector<char> is_open(n, 0);
  std::vector<std::pair<Track, int>> finished;  // (track, object)
  TrackId next_id = 0;
  std::vector<Eigen::Vector2d> projections[2] = {std::vector<Eigen::Vector2d>(n),
                                                 std::vector<Eigen::Vector2d>(n)};
  std::vector<char> visible[2] = {std::vector<char>(n), std::vector<char>(n)};
  std::vector<int> detection_of[2];
  for (int frame = 0; frame < options.frames; ++frame) {
    for (int view = 0; view < 2; ++view) {
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d& x = result.states[frame][i].position;
        const bool in_front = cameras[view]->IsInFront(x);
        projections[view][i] = in_front ? cameras[view]->Project(x) : Eigen::Vector2d::Zero();
        visible[view][i] = in_front && cameras[view]->IsInImage(projections[view][i]);
      }
      sequences[view]->frames[frame] =
          makers[view].Make(projections[view], visible[view], &detection_of[view], counts[view]);
    }
    for (int i = 0; i < n; ++i) {
      if (!visible[0][i] || !visible[1][i]) {
        if (is_open[i]) finished.emplace_back(std::move(open[i]), i);
        is_open[i] = 0;
        continue;
      }
      if (!is_open[i]) {
        open[i] = Track();
        open[i].id = next_id++;
        open[i].label = "object_" + std::to_string(i);
        is_open[i] = 1;
      }
      TrackPoint point;
      point.frame = frame;
      point.position = result.states[frame][i].position;
      point.left = projections[0][i];
      point.right = projections[1][i];
      point.left_index = detection_of[0][i];
      point.right_index = detection_of[1][i];
      open[i].points.push_back(point);
    }
  }
  for (int i = 0; i < n; ++i) {
    if (is_open[i]) finished.emplace_back(std::move(open[i]), i);
  }
  std::sort(finished.begin(), finished.end(),
            [](const auto& a, const auto& b) { return a.first.id < b.first.id; });
  for (auto& [track, object] : finished) {
    result.truth.Add(std::move(track));
    result.truth_objects.push_back(object);
  }
  return result;
}

}  // namespace swarmtrack
