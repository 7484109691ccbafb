#include "core/simulation/simulator.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"
#include "core/simulation/random.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace swarmtrack {
namespace {

SimulationOptions Options(int objects, double speed, double theta, int frames, int64_t seed) {
  SimulationOptions options;
  options.num_objects = objects;
  options.speed = speed;
  options.smoothness = theta;
  options.frames = frames;
  options.seed = seed;
  return options;
}

TEST(SimulationOptions, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_TRUE(SimulationOptions().Validate().empty());
  SimulationOptions bad;
  bad.num_objects = 0;
  bad.speed = -1;
  bad.smoothness = 1.5;
  bad.frames = 0;
  bad.noise_px = -1;
  bad.miss_fraction = 1;
  bad.clutter_per_frame = -2;
  bad.render_options.noise_sigma = -1;
  const std::vector<std::string> problems = bad.Validate();
  ASSERT_EQ(problems.size(), 8u);
  EXPECT_NE(problems[0].find("objects"), std::string::npos);
  EXPECT_NE(problems[1].find("speed"), std::string::npos);
  EXPECT_NE(problems[2].find("smoothness"), std::string::npos);
  EXPECT_NE(problems[3].find("frames"), std::string::npos);
  EXPECT_NE(problems[4].find("noise"), std::string::npos);
  EXPECT_NE(problems[5].find("miss"), std::string::npos);
  EXPECT_NE(problems[6].find("clutter"), std::string::npos);
  EXPECT_NE(problems[7].find("render noise"), std::string::npos);
  SimulationOptions nan_speed;
  nan_speed.speed = std::nan("");
  EXPECT_EQ(nan_speed.Validate().size(), 1u);
  EXPECT_THROW(Simulate(bad), Error);
}

TEST(Simulator, SpeedStaysInBandAndMovesByTheSpeed) {
  const double v = 0.02;
  const SimulationResult result = Simulate(Options(40, v, 0.7, 400, 5));
  ASSERT_EQ(result.states.size(), 400u);
  int at_low = 0, at_high = 0;
  double sum2 = 0;
  int steps = 0;
  for (size_t t = 0; t < result.states.size(); ++t) {
    for (size_t i = 0; i < result.states[t].size(); ++i) {
      const ObjectState& s = result.states[t][i];
      ASSERT_GE(s.speed, 0.5 * v);
      ASSERT_LE(s.speed, 1.5 * v);
      ASSERT_NEAR(s.direction.norm(), 1, 1e-12);
      ASSERT_TRUE((s.position.array() >= 0).all() && (s.position.array() <= 1).all());
      at_low += s.speed == 0.5 * v;
      at_high += s.speed == 1.5 * v;
      if (t == 0) {
        EXPECT_EQ(s.speed, v);
        continue;
      }
      const ObjectState& previous = result.states[t - 1][i];
      if (!s.bounced) {
        // Without a wall the step is exactly v_t along n_t.
        ASSERT_NEAR((s.position - previous.position - s.speed * s.direction).norm(), 0, 1e-14);
      } else {
        ASSERT_LE((s.position - previous.position).norm(), s.speed + 1e-15);
      }
      const double ds = s.speed - previous.speed;
      if (s.speed > 0.5 * v && s.speed < 1.5 * v && previous.speed > 0.5 * v &&
          previous.speed < 1.5 * v) {
        sum2 += ds * ds;
        ++steps;
      }
    }
  }
  // The random walk reaches both clamps over 400 frames.
  EXPECT_GT(at_low, 0);
  EXPECT_GT(at_high, 0);
  // Speed increments have sigma 0.05 v (unclamped steps only).
  EXPECT_NEAR(std::sqrt(sum2 / steps), 0.05 * v, 0.05 * 0.05 * v);
}

// Largest |cross| of consecutive steps without a bounce: 0 for straight lines.
double MaxTurn(const SimulationResult& result, int* triples) {
  double max_turn = 0;
  *triples = 0;
  for (size_t t = 1; t + 1 < result.states.size(); ++t) {
    for (size_t i = 0; i < result.states[t].size(); ++i) {
      if (result.states[t].at(i).bounced || result.states[t + 1][i].bounced) continue;
      const Eigen::Vector3d a = result.states[t][i].position - result.states[t - 1][i].position;
      const Eigen::Vector3d b = result.states[t + 1][i].position - result.states[t][i].position;
      max_turn = std::max(max_turn, a.normalized().cross(b.normalized()).norm());
      ++*triples;
    }
  }
  return max_turn;
}

TEST(Simulator, ThetaOneGivesStraightLinesBetweenBounces) {
  const SimulationResult straight = Simulate(Options(30, 0.04, 1.0, 200, 6));
  int triples = 0;
  EXPECT_LT(MaxTurn(straight, &triples), 1e-9);
  EXPECT_GT(triples, 4000);
  // Direction changes only at walls: each changed component is negated, on
  // an axis where the object is within one step of a wall.
  int bounces = 0;
  for (size_t t = 1; t < straight.states.size(); ++t) {
    for (size_t i = 0; i < straight.states[t].size(); ++i) {
      const ObjectState& now = straight.states[t][i];
      const ObjectState& before = straight.states[t - 1][i];
      if (!now.bounced) {
        ASSERT_LT((now.direction - before.direction).norm(), 1e-15);
        continue;
      }
      ++bounces;
      int flipped = 0;
      for (int axis = 0; axis < 3; ++axis) {
        if (now.direction[axis] == before.direction[axis]) continue;
        ASSERT_EQ(now.direction[axis], -before.direction[axis]);
        ASSERT_TRUE(now.position[axis] < now.speed || now.position[axis] > 1 - now.speed);
        ++flipped;
      }
      EXPECT_GE(flipped, 1);
    }
  }
  EXPECT_GT(bounces, 50);
  // The same check sees the turns of a smooth but not straight swarm.
  const SimulationResult curved = Simulate(Options(30, 0.04, 0.7, 50, 6));
  EXPECT_GT(MaxTurn(curved, &triples), 0.1);
}

TEST(Simulator, StartIsUniformInTheCubeWithIsotropicDirections) {
  const SimulationResult result = Simulate(Options(5000, 0.02, 0.7, 1, 7));
  Eigen::Vector3d mean_position = Eigen::Vector3d::Zero(), mean_direction = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_square = Eigen::Vector3d::Zero();
  for (const ObjectState& s : result.states[0]) {
    mean_position += s.position;
    mean_direction += s.direction;
    mean_square += s.direction.cwiseAbs2();
  }
  const double n = 5000;
  EXPECT_LT((mean_position / n - Eigen::Vector3d::Constant(0.5)).cwiseAbs().maxCoeff(), 0.015);
  EXPECT_LT((mean_direction / n).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_LT((mean_square / n - Eigen::Vector3d::Constant(1.0 / 3)).cwiseAbs().maxCoeff(), 0.015);
}

TEST(Simulator, ProtocolRigSeesNearlyAllOfTheCubeInBothCameras) {
  const StereoRig rig = MakeProtocolRig();
  Random random(8);
  const int n = 50000;
  int both = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x(random.Uniform(), random.Uniform(), random.Uniform());
    both += IsVisible(rig.left, x) && IsVisible(rig.right, x);
  }
  const double fraction = static_cast<double>(both) / n;
  RecordProperty("visible_fraction", std::to_string(fraction));
  // 0.99899 with 10^6 samples; the protocol says 99.9%.
  EXPECT_GT(fraction, 0.998);
  EXPECT_LT(fraction, 0.9998);
}

// Mean squared residual of detections against the noise-free projections of
// the objects they show, for detections that show one object.
double EstimateNoiseSigma(const SimulationResult& result, int view) {
  const DetectionSequence& detections = view == 0 ? result.left : result.right;
  double sum2 = 0;
  int64_t count = 0;
  for (const Track& track : result.truth.tracks()) {
    for (const TrackPoint& point : track.points) {
      const int index = view == 0 ? point.left_index : point.right_index;
      if (index < 0) continue;
      const Detection& detection = detections.frames[point.frame][index];
      if (detection.merged) continue;
      const Eigen::Vector2d truth = view == 0 ? point.left : point.right;
      sum2 += (Eigen::Vector2d(detection.x, detection.y) - truth).squaredNorm();
      count += 2;
    }
  }
  return std::sqrt(sum2 / static_cast<double>(count));
}

TEST(Simulator, DetectionNoiseHasTheRequestedSigma) {
  SimulationOptions options = Options(150, 0.02, 0.7, 100, 9);
  const SimulationResult result = Simulate(options);
  EXPECT_NEAR(EstimateNoiseSigma(result, 0), 1.0, 0.05);
  EXPECT_NEAR(EstimateNoiseSigma(result, 1), 1.0, 0.05);
  options.frames = 30;
  options.noise_px = 2.5;
  EXPECT_NEAR(EstimateNoiseSigma(Simulate(options), 0), 2.5, 0.125);
  options.noise_px = 0;
  EXPECT_EQ(EstimateNoiseSigma(Simulate(options), 1), 0);
}

TEST(Simulator, CloseBlobsMergeIntoOneDetectionAtTheirMean) {
  SimulationOptions options = Options(300, 0.02, 0.7, 25, 10);
  options.noise_px = 0;  // detections then sit exactly at the cluster mean
  const SimulationResult result = Simulate(options);
  EXPECT_GT(result.left_counts.merged_detections, 20);
  for (int view = 0; view < 2; ++view) {
    const Camera& camera = view == 0 ? result.rig.left : result.rig.right;
    const DetectionSequence& detections = view == 0 ? result.left : result.right;
    for (int frame = 0; frame < options.frames; ++frame) {
      // Recompute visibility and the members of each detection from the truth.
      std::map<int, std::vector<Eigen::Vector2d>> members;
      std::vector<std::pair<Eigen::Vector2d, int>> visible;
      for (const Track& track : result.truth.tracks()) {
        const TrackPoint* point = track.At(frame);
        if (point == nullptr) continue;
        const int index = view == 0 ? point->left_index : point->right_index;
        const Eigen::Vector2d projection = view == 0 ? point->left : point->right;
        ASSERT_GE(index, 0);  // no misses requested
        EXPECT_LT((camera.Project(point->position) - projection).norm(), 1e-9);
        members[index].push_back(projection);
        visible.emplace_back(projection, index);
      }
      for (size_t a = 0; a < visible.size(); ++a) {
        for (size_t b = a + 1; b < visible.size(); ++b) {
          if ((visible[a].first - visible[b].first).norm() < options.blob_diameter_px) {
            ASSERT_EQ(visible[a].second, visible[b].second) << "frame " << frame;
          }
        }
      }
      for (const auto& [index, projections] : members) {
        const Detection& detection = detections.frames[frame][index];
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const Eigen::Vector2d& p : projections) mean += p;
        mean /= static_cast<double>(projections.size());
        // Objects seen in one camera only may also belong to a merge.
        if (projections.size() > 1) {
          EXPECT_TRUE(detection.merged);
        }
        if (!detection.merged) {
          EXPECT_LT((Eigen::Vector2d(detection.x, detection.y) - mean).norm(), 1e-9);
        }
      }
    }
  }
}

TEST(Simulator, DetectionsAreInRasterOrderAndCountsAddUp) {
  SimulationOptions options = Options(150, 0.02, 0.7, 50, 11);
  options.clutter_per_frame = 4;
  const SimulationResult result = Simulate(options);
  for (const DetectionSequence* sequence : {&result.left, &result.right}) {
    ASSERT_EQ(sequence->frames.size(), 50u);
    for (const auto& frame : sequence->frames) {
      for (size_t k = 1; k < frame.size(); ++k) {
        ASSERT_TRUE(frame[k - 1].y < frame[k].y ||
                    (frame[k - 1].y == frame[k].y && frame[k - 1].x <= frame[k].x));
      }
    }
  }
  for (const auto* counts : {&result.left_counts, &result.right_counts}) {
    // Each visible object is one detection unless it hides in a merge.
    EXPECT_EQ(counts->detections, counts->visible - counts->objects_in_merges +
                                      counts->merged_detections - counts->missed + counts->clutter);
    EXPECT_EQ(counts->missed, 0);
    EXPECT_NEAR(static_cast<double>(counts->clutter) / options.frames, 4.0, 0.6);
  }
  EXPECT_EQ(result.left.TotalCount(), result.left_counts.detections);
}

TEST(Simulator, MissesDropDetectionsWithoutChangingTheRest) {
  SimulationOptions options = Options(150, 0.02, 0.7, 40, 12);
  const SimulationResult full = Simulate(options);
  options.miss_fraction = 0.2;
  options.clutter_per_frame = 3;
  const SimulationResult missing = Simulate(options);
  int64_t points = 0, dropped = 0;
  for (size_t k = 0; k < full.truth.size(); ++k) {
    const Track& a = full.truth.tracks()[k];
    const Track& b = missing.truth.tracks()[k];
    ASSERT_EQ(a.points.size(), b.points.size());  // same motion, same ground truth
    for (size_t j = 0; j < a.points.size(); ++j) {
      EXPECT_EQ(a.points[j].position, b.points[j].position);
      ++points;
      const int index = b.points[j].left_index;
      if (index < 0) {
        ++dropped;
        continue;
      }
      // Surviving detections keep their noise.
      const Detection& kept = missing.left.frames[b.points[j].frame][index];
      const Detection& original = full.left.frames[a.points[j].frame][a.points[j].left_index];
      EXPECT_EQ(kept.x, original.x);
      EXPECT_EQ(kept.y, original.y);
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / points, 0.2, 0.02);
  const CameraSimulationCounts& counts = missing.left_counts;
  EXPECT_EQ(counts.detections, counts.visible - counts.objects_in_merges +
                                   counts.merged_detections - counts.missed + counts.clutter);
  const double blobs =
      static_cast<double>(counts.visible - counts.objects_in_merges + counts.merged_detections);
  EXPECT_NEAR(counts.missed / blobs, 0.2, 0.02);
}

TEST(Simulator, GroundTruthRunsAreMaximalAndVisibleInBoth) {
  // A zoomed-in rig sees only part of the cube, so objects enter and leave.
  StereoRig rig = MakeProtocolRig();
  for (Camera* camera : {&rig.left, &rig.right}) {
    camera->K(0, 0) *= 2.5;
    camera->K(1, 1) *= 2.5;
  }
  const SimulationOptions options = Options(60, 0.03, 0.5, 120, 13);
  const SimulationResult result = Simulate(options, rig);
  ASSERT_EQ(result.truth_objects.size(), result.truth.size());
  ASSERT_TRUE(result.truth.CheckInvariants().empty());
  const auto both = [&](int object, int frame) {
    if (frame < 0 || frame >= options.frames) return false;
    const Eigen::Vector3d& x = result.states[frame][object].position;
    return IsVisible(rig.left, x) && IsVisible(rig.right, x);
  };
  int64_t both_visible = 0;
  for (int object = 0; object < options.num_objects; ++object) {
    for (int frame = 0; frame < options.frames; ++frame) both_visible += both(object, frame);
  }
  EXPECT_EQ(result.truth.PointCount(), both_visible);  // every both-visible pair is covered
  int split_objects = 0;
  std::map<int, int> runs_per_object;
  TrackId expected_id = 0;
  for (size_t k = 0; k < result.truth.size(); ++k) {
    const Track& track = result.truth.tracks()[k];
    const int object = result.truth_objects[k];
    EXPECT_EQ(track.id, expected_id++);
    EXPECT_EQ(track.label, "object_" + std::to_string(object));
    EXPECT_FALSE(both(object, track.FirstFrame() - 1));
    EXPECT_FALSE(both(object, track.LastFrame() + 1));
    for (size_t j = 0; j < track.points.size(); ++j) {
      const TrackPoint& point = track.points[j];
      EXPECT_EQ(point.frame, track.FirstFrame() + static_cast<int>(j));  // no gaps inside a run
      EXPECT_TRUE(both(object, point.frame));
      EXPECT_EQ(point.position, result.states[point.frame][object].position);
      EXPECT_EQ(point.left, rig.left.Project(point.position));
      EXPECT_EQ(point.right, rig.right.Project(point.position));
    }
    if (++runs_per_object[object] == 2) ++split_objects;
  }
  EXPECT_GT(split_objects, 5);  // the test really sees objects leave and come back
  EXPECT_LT(both_visible, static_cast<int64_t>(options.num_objects) * options.frames * 9 / 10);
}

TEST(Simulator, SameSeedSameScenarioDifferentSeedDifferent) {
  const SimulationOptions options = Options(50, 0.02, 0.7, 30, 14);
  const SimulationResult a = Simulate(options);
  const SimulationResult b = Simulate(options);
  EXPECT_EQ(a.truth, b.truth);
  ASSERT_EQ(a.left.TotalCount(), b.left.TotalCount());
  for (size_t f = 0; f < a.left.frames.size(); ++f) {
    for (size_t k = 0; k < a.left.frames[f].size(); ++k) {
      ASSERT_EQ(a.left.frames[f][k].x, b.left.frames[f][k].x);
    }
  }
  SimulationOptions other = options;
  other.seed = 15;
  EXPECT_NE(Simulate(other).truth, a.truth);
}

TEST(SimulationOptions, ScenarioFamilyKnobsAreChecked) {
  SimulationOptions bad;
  bad.hide_rate = 1.5;
  bad.hide_min_frames = 5;
  bad.hide_max_frames = 2;
  bad.border_miss_px = -1;
  bad.saccade_rate = -0.1;
  bad.saccade_min_deg = 120;
  bad.saccade_max_deg = 60;
  bad.saccade_min_frames = 0;
  bad.saccade_min_speed_ratio = 0;
  bad.speed_spread = 1;
  const std::vector<std::string> problems = bad.Validate();
  ASSERT_EQ(problems.size(), 8u);
  EXPECT_NE(problems[0].find("hide rate"), std::string::npos);
  EXPECT_NE(problems[1].find("hidden spells"), std::string::npos);
  EXPECT_NE(problems[2].find("border"), std::string::npos);
  EXPECT_NE(problems[3].find("saccade rate"), std::string::npos);
  EXPECT_NE(problems[4].find("120 to 60"), std::string::npos);
  EXPECT_NE(problems[5].find("saccades must last"), std::string::npos);
  EXPECT_NE(problems[6].find("speed ratios"), std::string::npos);
  EXPECT_NE(problems[7].find("speed spread"), std::string::npos);
}

TEST(Simulator, NeutralFamilyKnobsKeepTheProtocolScenario) {
  SimulationOptions options = Options(60, 0.02, 0.7, 30, 3);
  const SimulationResult protocol = Simulate(options);
  // Knobs whose rate is zero draw nothing, whatever their other settings.
  options.saccade_min_deg = 10;
  options.saccade_max_frames = 9;
  options.hide_max_frames = 20;
  const SimulationResult same = Simulate(options);
  EXPECT_EQ(protocol.truth, same.truth);
  EXPECT_EQ(protocol.left.frames.size(), same.left.frames.size());
  for (size_t t = 0; t < protocol.left.frames.size(); ++t) {
    ASSERT_EQ(protocol.left.frames[t].size(), same.left.frames[t].size());
    for (size_t k = 0; k < protocol.left.frames[t].size(); ++k) {
      EXPECT_EQ(protocol.left.frames[t][k].x, same.left.frames[t][k].x);
    }
  }
}

double AngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

TEST(Simulator, SaccadesTurnByTheirAngleOverTheirFramesAndChangeSpeed) {
  SimulationOptions options = Options(80, 0.01, 1.0, 200, 4);  // straight lines between turns
  options.saccade_rate = 0.03;
  options.saccade_min_deg = options.saccade_max_deg = 90;
  options.saccade_min_frames = options.saccade_max_frames = 3;
  options.saccade_min_speed_ratio = options.saccade_max_speed_ratio = 2;
  const SimulationResult result = Simulate(options);
  int turns = 0;
  for (int i = 0; i < options.num_objects; ++i) {
    for (int t = 1; t + 3 < options.frames; ++t) {
      const ObjectState& before = result.states[t - 1][i];
      if (!result.states[t][i].turning || before.turning) continue;
      bool bounced = false;
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(result.states[t + k][i].turning);
        bounced = bounced || result.states[t + k][i].bounced;
      }
      if (bounced) continue;  // a wall reflected part of the direction
      ++turns;
      EXPECT_NEAR(AngleDegrees(before.direction, result.states[t + 2][i].direction), 90, 1e-6);
      EXPECT_NEAR(AngleDegrees(before.direction, result.states[t][i].direction), 30, 1e-6);
      // The new cruise speed is reached by the turn's end, and the speed
      // wanders around it afterwards.
      EXPECT_NEAR(result.states[t][i].cruise_speed, 2 * options.speed, 1e-12);
      EXPECT_NEAR(result.states[t + 2][i].speed, 2 * options.speed, 0.35 * options.speed);
    }
  }
  EXPECT_GT(turns, 100);  // about 80 objects x 200 frames x 0.03 / (1 + 3 x 0.03)
}

TEST(Simulator, SpeedSpreadGivesEachObjectItsOwnCruiseSpeed) {
  SimulationOptions options = Options(200, 0.02, 0.7, 2, 6);
  options.speed_spread = 0.5;
  const SimulationResult result = Simulate(options);
  double lowest = 1, highest = 0;
  for (const ObjectState& state : result.states[0]) {
    EXPECT_GE(state.cruise_speed, 0.5 * options.speed);
    EXPECT_LT(state.cruise_speed, 1.5 * options.speed);
    EXPECT_EQ(state.speed, state.cruise_speed);
    lowest = std::min(lowest, state.cruise_speed);
    highest = std::max(highest, state.cruise_speed);
  }
  EXPECT_LT(lowest, 0.6 * options.speed);
  EXPECT_GT(highest, 1.4 * options.speed);
}

TEST(Simulator, HiddenSpellsLastTheirFramesAndStayInTheGroundTruth) {
  SimulationOptions options = Options(100, 0.02, 0.7, 120, 7);
  options.hide_rate = 0.02;
  options.hide_min_frames = options.hide_max_frames = 4;
  const SimulationResult result = Simulate(options);
  const SimulationResult protocol = Simulate(Options(100, 0.02, 0.7, 120, 7));
  EXPECT_EQ(result.truth.size(), protocol.truth.size());  // visibility, not detection
  std::map<int, int> runs;  // run length -> count, runs inside a truth track only
  for (const Track& track : result.truth.tracks()) {
    int run = 0;
    for (size_t j = 0; j < track.points.size(); ++j) {
      if (track.points[j].left_index < 0) {
        ++run;
        continue;
      }
      if (run > 0 && static_cast<int>(j) > run) ++runs[run];  // not at the track's start
      run = 0;
    }
  }
  ASSERT_FALSE(runs.empty());
  for (const auto& [length, count] : runs) {
    EXPECT_EQ(length % 4, 0) << count << " runs of " << length;
  }
  for (const CameraSimulationCounts* counts : {&result.left_counts, &result.right_counts}) {
    EXPECT_NEAR(static_cast<double>(counts->hidden) / counts->visible, 0.02 * 4 / (1 + 0.02 * 3),
                0.015);
    EXPECT_EQ(counts->detections, counts->visible - counts->hidden - counts->objects_in_merges +
                                      counts->merged_detections - counts->missed + counts->clutter);
  }
}

TEST(Simulator, ObjectsOnTheImageEdgeAreNotDetected) {
  SimulationOptions options = Options(300, 0.02, 0.7, 20, 8);
  options.noise_px = 0;
  options.border_miss_px = 60;
  const SimulationResult result = Simulate(options);
  EXPECT_GT(result.left_counts.hidden, 0);
  const Camera& camera = result.rig.left;
  for (const auto& frame : result.left.frames) {
    for (const Detection& detection : frame) {
      EXPECT_GE(detection.x, 60 - 0.5);
      EXPECT_LE(detection.x, camera.width - 0.5 - 60);
      EXPECT_GE(detection.y, 60 - 0.5);
      EXPECT_LE(detection.y, camera.height - 0.5 - 60);
    }
  }
}

}  // namespace
}  // namespace swarmtrack
