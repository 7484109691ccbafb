#include "core/reconstruction/reconstruction_controller.h"

#include "core/evaluation/evaluation.h"
#include "core/geometry/protocol_rig.h"
#include "core/simulation/simulator.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

namespace swarmtrack {
namespace {

struct RunResult {
  RunStatus status = RunStatus::kFailed;
  TrackSet tracks;
  ReconstructionStats stats;
};

RunResult Reconstruct(const DetectionSequence& left, const DetectionSequence& right,
                      const StereoRig& rig, const ReconstructionOptions& options) {
  DetectionSequenceSource source(left, right);
  ReconstructionController controller(rig, options, &source);
  RunResult result;
  result.status = controller.Run();
  EXPECT_EQ(result.status, RunStatus::kSuccess) << controller.error_message();
  result.stats = controller.stats();
  result.tracks = controller.TakeTracks();
  return result;
}

SimulationResult ProtocolScenario(int objects, int frames, int64_t seed) {
  SimulationOptions options;
  options.num_objects = objects;
  options.speed = 0.02;
  options.smoothness = 0.7;
  options.frames = frames;
  options.seed = seed;
  return Simulate(options);
}

// Projects world points into both views with seeded noise; centres closer
// than 5 px merge into one detection at their mean, as in the protocol.
void AddDetections(const StereoRig& rig, const std::vector<Eigen::Vector3d>& points,
                   std::mt19937_64* rng, DetectionSequence* left, DetectionSequence* right) {
  std::normal_distribution<double> noise(0.0, 0.3);
  for (int view = 0; view < 2; ++view) {
    const Camera& camera = view == 0 ? rig.left : rig.right;
    std::vector<Eigen::Vector2d> centres;
    for (const Eigen::Vector3d& p : points) centres.push_back(camera.Project(p));
    std::vector<Detection> blobs;
    std::vector<bool> used(centres.size(), false);
    for (size_t i = 0; i < centres.size(); ++i) {
      if (used[i]) continue;
      Eigen::Vector2d sum = centres[i];
      int members = 1;
      for (size_t j = i + 1; j < centres.size(); ++j) {
        if (!used[j] && (centres[j] - centres[i]).norm() < 5.0) {
          used[j] = true;
          sum += centres[j];
          ++members;
        }
      }
      Detection blob;
      blob.x = sum.x() / members + noise(*rng);
      blob.y = sum.y() / members + noise(*rng);
      blob.merged = members > 1;
      blobs.push_back(blob);
    }
    (view == 0 ? left : right)->frames.push_back(blobs);
  }
}

// The paper's Fig. 3: objects in one epipolar plane (every left blob lies on
// the epipolar line of every right blob: stereo matching alone cannot tell
// them apart) whose images cross in both views.
TEST(ReconstructionControllerTest, IdentitiesSurviveCrossingsWithEpipolarAmbiguity) {
  const StereoRig rig = MakeProtocolRig();
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  const Eigen::Vector3d baseline = (rig.right.Center() - rig.left.Center()).normalized();
  const Eigen::Vector3d toward = centre - rig.left.Center();
  const Eigen::Vector3d in_plane = (toward - toward.dot(baseline) * baseline).normalized();
  const Eigen::Vector3d d1 = (baseline + 0.6 * in_plane).normalized();
  const Eigen::Vector3d d2 = (-baseline + 0.9 * in_plane).normalized();
  const Eigen::Vector3d out_of_plane = baseline.cross(in_plane);
  const int frames = 30;
  std::vector<std::vector<Eigen::Vector3d>> truth(3);
  for (int t = 0; t < frames; ++t) {
    const double s = 0.015 * (t - 15);
    truth[0].push_back(centre + s * d1);
    truth[1].push_back(centre + 0.08 * in_plane + s * d2);
    // A third object crossing the other two in the left image only.
    truth[2].push_back(centre + 0.1 * out_of_plane + s * (-d1 + out_of_plane).normalized());
  }
  // Preconditions: the left-image order of objects 0 and 1 swaps, and so
  // does the right-image order (they cross in both views).
  const auto order = [&](const Camera& camera, int t) {
    return camera.Project(truth[0][t]).x() < camera.Project(truth[1][t]).x();
  };
  ASSERT_NE(order(rig.left, 0), order(rig.left, frames - 1));
  ASSERT_NE(order(rig.right, 0), order(rig.right, frames - 1));

  std::mt19937_64 rng(5);
  DetectionSequence left, right;
  for (int t = 0; t < frames; ++t) {
    AddDetections(rig, {truth[0][t], truth[1][t], truth[2][t]}, &rng, &left, &right);
  }
  TrackSet truth_set;
  for (int k = 0; k < 3; ++k) {
    Track track;
    track.id = k;
    for (int t = 0; t < frames; ++t) {
      TrackPoint point;
      point.frame = t;
      point.position = truth[k][t];
      track.points.push_back(point);
    }
    truth_set.Add(track);
  }
  ReconstructionOptions options;
  options.kinetic_threshold = 0.05;
  const RunResult result = Reconstruct(left, right, rig, options);
  const EvaluationResult evaluation = Evaluate(truth_set, result.tracks, EvaluationOptions());
  // Every object keeps one identity from the first to the last frame.
  EXPECT_EQ(evaluation.complete_tracks, 3) << FormatEvaluationSummary(evaluation);
  EXPECT_EQ(evaluation.false_tracks, 0);
  EXPECT_EQ(evaluation.id_switches, 0);
}

// The protocol reports the mean over 3 seeds (benchmark-protocol.md).
TEST(ReconstructionControllerTest, ThirtyObjectsPaperProtocol) {
  double ct = 0, pr = 0;
  for (int64_t seed : {1, 2, 3}) {
    const SimulationResult sim = ProtocolScenario(30, 60, seed);
    const RunResult result = Reconstruct(sim.left, sim.right, sim.rig, ReconstructionOptions());
    const EvaluationResult evaluation = Evaluate(sim.truth, result.tracks, EvaluationOptions());
    std::cout << "seed " << seed << ": " << FormatEvaluationSummary(evaluation) << "\n";
    ct += evaluation.ct / 3;
    pr += evaluation.pr / 3;
    for (const Track& track : result.tracks.tracks()) {
      for (const TrackPoint& point : track.points) {
        ASSERT_TRUE(point.HasPosition());
        ASSERT_GE(point.left_index, 0);
        ASSERT_GE(point.right_index, 0);
      }
    }
  }
  EXPECT_GE(ct, 0.95);
  EXPECT_GE(pr, 0.95);
}

// Points of the first frame within kappa of an object there.
int CorrectFirstFramePoints(const TrackSet& truth, const TrackSet& tracks) {
  std::vector<Eigen::Vector3d> objects;
  for (const Track& track : truth.tracks()) {
    if (!track.points.empty() && track.points.front().frame == 0) {
      objects.push_back(track.points.front().position);
    }
  }
  int correct = 0;
  for (const Track& track : tracks.tracks()) {
    if (track.points.empty() || track.points.front().frame != 0) continue;
    for (const Eigen::Vector3d& object : objects) {
      if ((track.points.front().position - object).norm() < EvaluationOptions().kappa) {
        ++correct;
        break;
      }
    }
  }
  return correct;
}

TEST(ReconstructionControllerTest, BackwardStartFindsTheFirstFramesPairings) {
  // 100 objects: at the first frame, pairs of objects near one epipolar line
  // pair crosswise about as cheaply as correctly. Solving the first frames
  // backwards reaches the first frame with their motion known.
  int backward = 0, paper = 0, objects = 0;
  for (int64_t seed : {1, 3}) {
    const SimulationResult sim = ProtocolScenario(100, 20, seed);
    for (const Track& track : sim.truth.tracks()) objects += track.points.front().frame == 0;
    ReconstructionOptions options;
    ASSERT_GT(options.reverse_start_frames, 1);
    backward += CorrectFirstFramePoints(sim.truth,
                                        Reconstruct(sim.left, sim.right, sim.rig, options).tracks);
    options.reverse_start_frames = 0;
    paper += CorrectFirstFramePoints(sim.truth,
                                     Reconstruct(sim.left, sim.right, sim.rig, options).tracks);
  }
  EXPECT_GE(backward, 0.98 * objects) << "paper's start: " << paper << " of " << objects;
  EXPECT_LT(paper, backward);
}

TEST(ReconstructionControllerTest, WeakCalibrationWithImageSmoothMotionGives2DTracks) {
  const SimulationResult sim = ProtocolScenario(30, 60, 7);
  StereoRig weak;
  weak.weak = true;
  weak.F = sim.rig.F;
  weak.left.width = weak.right.width = sim.rig.left.width;
  weak.left.height = weak.right.height = sim.rig.left.height;
  ReconstructionOptions options;
  options.kinetic_model = KineticModel::kImageSmoothMotion;
  const RunResult result = Reconstruct(sim.left, sim.right, weak, options);
  ASSERT_FALSE(result.tracks.empty());
  for (const Track& track : result.tracks.tracks()) {
    for (const TrackPoint& point : track.points) {
      ASSERT_FALSE(point.HasPosition());
      ASSERT_TRUE(point.HasLeft() && point.HasRight());
    }
  }
  EvaluationOptions image;
  image.space = EvaluationSpace::kImage;
  image.kappa_px = 4.0;
  const EvaluationResult evaluation = Evaluate(sim.truth, result.tracks, image);
  EXPECT_GE(evaluation.ct, 0.9) << FormatEvaluationSummary(evaluation);
  EXPECT_GE(evaluation.pr, 0.9) << FormatEvaluationSummary(evaluation);

  // NN and SM need 3D: the run fails with a message instead of guessing.
  options.kinetic_model = KineticModel::kSmoothMotion;
  DetectionSequenceSource source(sim.left, sim.right);
  ReconstructionController controller(weak, options, &source);
  EXPECT_EQ(controller.Run(), RunStatus::kFailed);
  EXPECT_NE(controller.error_message().find("imsm"), std::string::npos);
}

TEST(ReconstructionControllerTest, InvalidOptionsFail) {
  const SimulationResult sim = ProtocolScenario(5, 5, 1);
  ReconstructionOptions options;
  options.num_configurations = 0;
  options.epipolar_threshold_px = -1;
  EXPECT_EQ(options.Validate().size(), 2u);
  DetectionSequenceSource source(sim.left, sim.right);
  ReconstructionController controller(sim.rig, options, &source);
  EXPECT_EQ(controller.Run(), RunStatus::kFailed);
  EXPECT_NE(controller.error_message().find("num_configurations"), std::string::npos);
}

TEST(ReconstructionControllerTest, StopReturnsWithinOneFrame) {
  const SimulationResult sim = ProtocolScenario(20, 40, 3);
  DetectionSequenceSource source(sim.left, sim.right);
  ReconstructionOptions options;
  options.estimation_frames = 10;
  ReconstructionController controller(sim.rig, options, &source);
  StopToken stop;
  controller.SetStopToken(stop);
  std::vector<ReconstructionProgress> reports;
  controller.SetProgressCallback([&](const ReconstructionProgress& progress) {
    reports.push_back(progress);
    if (progress.frame == 15) stop.RequestStop();
  });
  EXPECT_EQ(controller.Run(), RunStatus::kCancelled);
  ASSERT_EQ(reports.size(), 15u);  // no frame solved after the request
  EXPECT_EQ(controller.stats().frames, 15);
  EXPECT_EQ(reports.back().total, 40);
  EXPECT_GT(reports.back().live_configurations, 0);
}

TEST(ReconstructionControllerTest, SameTracksWithOneAndTwoThreads) {
  const SimulationResult sim = ProtocolScenario(25, 30, 11);
  ReconstructionOptions options;
  options.num_threads = 1;
  const RunResult one = Reconstruct(sim.left, sim.right, sim.rig, options);
  options.num_threads = 2;
  const RunResult two = Reconstruct(sim.left, sim.right, sim.rig, options);
  ASSERT_FALSE(one.tracks.empty());
  EXPECT_TRUE(one.tracks == two.tracks);
}

TEST(ReconstructionControllerTest, TracksStreamOutAndHistoryStaysBounded) {
  // Dropped detections end tracks all along the recording.
  SimulationOptions scenario;
  scenario.num_objects = 8;
  scenario.frames = 160;
  scenario.seed = 2;
  scenario.miss_fraction = 0.03;
  const SimulationResult sim = Simulate(scenario);
  ReconstructionOptions options;
  options.num_configurations = 8;
  options.num_initial_assignments = 8;
  options.commit_delay = 6;
  DetectionSequenceSource source(sim.left, sim.right);
  ReconstructionController controller(sim.rig, options, &source);
  std::vector<int64_t> progress_tracks;
  std::vector<TrackId> streamed;
  int64_t last_frame_when_streamed = -1;
  int64_t solved = 0;
  controller.SetProgressCallback([&](const ReconstructionProgress& progress) {
    solved = progress.frame;
    progress_tracks.push_back(progress.tracks);
  });
  controller.SetTrackCallback([&](Track&& track) {
    streamed.push_back(track.id);
    if (streamed.size() == 1) last_frame_when_streamed = solved;
  });
  ASSERT_EQ(controller.Run(), RunStatus::kSuccess) << controller.error_message();
  ASSERT_GT(streamed.size(), 2u);
  for (size_t i = 0; i < streamed.size(); ++i) EXPECT_EQ(streamed[i], static_cast<TrackId>(i));
  // Tracks came out while later frames were still being solved.
  EXPECT_LT(last_frame_when_streamed, 100);
  EXPECT_TRUE(controller.tracks().empty());
  // The tree never holds more than the beam times the commit window.
  const ReconstructionStats& stats = controller.stats();
  EXPECT_LE(stats.peak_live_nodes,
            static_cast<int64_t>(options.num_configurations) * (options.commit_delay + 3));
  EXPECT_EQ(stats.frames, 160);
}

// Removes object `object`'s blob from one view over [first, last] of a
// simulated recording (the simulator's truth names each object's blob).
void HideInOneView(SimulationResult* sim, int object, int view, int first, int last) {
  DetectionSequence& sequence = view == 0 ? sim->left : sim->right;
  for (size_t k = 0; k < sim->truth.size(); ++k) {
    if (sim->truth_objects[k] != object) continue;
    for (const TrackPoint& point : sim->truth.tracks()[k].points) {
      if (point.frame < first || point.frame > last) continue;
      const int index = view == 0 ? point.left_index : point.right_index;
      ASSERT_GE(index, 0);
      std::vector<Detection>& blobs = sequence.frames[point.frame];
      // Move it far outside the image rather than erase it, so the other
      // objects' truth indices stay valid.
      blobs[index].x = -1e6;
      blobs[index].y = -1e6;
    }
  }
}

// The reconstructed track that holds `object` at `frame`, or null.
const Track* TrackOf(const TrackSet& tracks, const SimulationResult& sim, int object, int frame) {
  Eigen::Vector3d truth = Eigen::Vector3d::Constant(NAN);
  for (size_t k = 0; k < sim.truth.size(); ++k) {
    if (sim.truth_objects[k] != object) continue;
    if (const TrackPoint* point = sim.truth.tracks()[k].At(frame)) truth = point->position;
  }
  for (const Track& track : tracks.tracks()) {
    const TrackPoint* point = track.At(frame);
    if (point != nullptr && (point->position - truth).norm() < 0.01) return &track;
  }
  return nullptr;
}

TEST(ReconstructionControllerTest, ATrackCoastsThroughFramesSeenByOneCameraOnly) {
  // One object of a sparse swarm loses its right blob for 3 frames, and
  // another for 5: with joins on, each stays one track, and the frames in
  // between lie on the left camera's ray (flag one_view), near the truth.
  SimulationResult sim = ProtocolScenario(12, 40, 21);
  ASSERT_EQ(sim.truth.size(), 12u);  // every object visible throughout
  HideInOneView(&sim, 3, 1, 15, 17);
  HideInOneView(&sim, 7, 1, 20, 24);
  ReconstructionOptions options;
  options.num_threads = 1;
  const RunResult before = Reconstruct(sim.left, sim.right, sim.rig, options);
  // Without joins each object is cut in two (this is what failed before).
  EXPECT_NE(TrackOf(before.tracks, sim, 3, 14), TrackOf(before.tracks, sim, 3, 18));
  options.bridge_max_gap = 5;
  options.bridge_min_length = 3;
  const RunResult run = Reconstruct(sim.left, sim.right, sim.rig, options);
  for (const auto& [object, first, last] : {std::tuple{3, 15, 17}, std::tuple{7, 20, 24}}) {
    const Track* track = TrackOf(run.tracks, sim, object, first - 1);
    ASSERT_NE(track, nullptr) << "object " << object;
    EXPECT_EQ(track, TrackOf(run.tracks, sim, object, last + 1)) << "object " << object;
    const Track& truth = sim.truth.tracks()[object];
    for (int frame = first; frame <= last; ++frame) {
      const TrackPoint* point = track->At(frame);
      ASSERT_NE(point, nullptr) << "object " << object << " frame " << frame;
      EXPECT_TRUE(point->HasFlag(kFlagOneView)) << "object " << object << " frame " << frame;
      EXPECT_GE(point->left_index, 0);
      EXPECT_EQ(point->right_index, -1);
      // Within the protocol's match distance kappa.
      EXPECT_LT((point->position - truth.At(frame)->position).norm(), 0.015)
          << "object " << object << " frame " << frame;
    }
  }
  EXPECT_GE(run.stats.one_view_points, 8);
}

}  // namespace
}  // namespace swarmtrack
