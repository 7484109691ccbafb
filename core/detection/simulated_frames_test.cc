// Detection on the simulator's own rendered frames (core/simulation), scored
// against the noise-free projections of every object.
#include "core/detection/detection_controller.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/video_source.h"
#include "core/simulation/renderer.h"
#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace swarmtrack {
namespace {

struct Projection {
  double x = 0;
  double y = 0;
  double radius = 0;  // pixels
};

std::vector<Projection> ProjectAll(const Camera& camera, const std::vector<ObjectState>& states,
                                   double object_radius) {
  std::vector<Projection> projections;
  for (const ObjectState& state : states) {
    const double depth = camera.CamFromWorld(state.position).z();
    if (depth <= object_radius) continue;
    const Eigen::Vector2d pixel = camera.Project(state.position);
    projections.push_back({pixel.x(), pixel.y(), ProjectedRadius(camera, object_radius, depth)});
  }
  return projections;
}

TEST(SimulatedFramesTest, MeetsTheAccuracyTargetsOnRenderedSimulatorFrames) {
  SimulationOptions options;
  options.num_objects = 150;
  options.frames = 12;
  options.seed = 3;
  const SimulationResult result = Simulate(options);

  for (const View view : {View::kLeft, View::kRight}) {
    const Camera& camera = view == View::kLeft ? result.rig.left : result.rig.right;
    std::vector<cv::Mat> images;
    for (int f = 0; f < options.frames; ++f) {
      images.push_back(RenderSimulationFrame(result, options, f, view));
    }
    MemoryFrameSource source("simulated", images);
    DetectionController controller(DetectionOptions{});
    ASSERT_EQ(controller.Run(source), RunStatus::kSuccess);
    const DetectionSequence& detections = controller.detections()[0];
    EXPECT_NEAR(controller.summaries()[0].noise_sigma, options.render_options.noise_sigma, 0.3);

    int isolated = 0;
    int found = 0;
    int false_detections = 0;
    double squared_error = 0;
    for (int f = 0; f < options.frames; ++f) {
      const auto truth = ProjectAll(camera, result.states[f], options.object_radius);
      for (size_t i = 0; i < truth.size(); ++i) {
        const Projection& object = truth[i];
        // Isolated: fully inside the image and no other disc within 12 px.
        const double border = object.radius + 2;
        if (object.x < border || object.y < border || object.x > camera.width - 1 - border ||
            object.y > camera.height - 1 - border) {
          continue;
        }
        bool alone = true;
        for (size_t j = 0; j < truth.size() && alone; ++j) {
          if (j != i && std::hypot(truth[j].x - object.x, truth[j].y - object.y) < 12) {
            alone = false;
          }
        }
        if (!alone) continue;
        ++isolated;
        double best = 1.0;  // match radius, pixels
        for (const Detection& detection : detections.frames[f]) {
          best = std::min(best, std::hypot(detection.x - object.x, detection.y - object.y));
        }
        if (best < 1.0) {
          ++found;
          squared_error += best * best;
        }
      }
      for (const Detection& detection : detections.frames[f]) {
        bool near_object = false;
        for (const Projection& object : truth) {
          if (std::hypot(detection.x - object.x, detection.y - object.y) < 2 * object.radius + 1) {
            near_object = true;
            break;
          }
        }
        if (!near_object) ++false_detections;
      }
    }
    const double recall = static_cast<double>(found) / isolated;
    const double rms = std::sqrt(squared_error / found);
    const double false_rate =
        static_cast<double>(false_detections) / std::max<int64_t>(1, detections.TotalCount());
    std::printf("%s: isolated %d recall %.5f rms %.4f px false %d of %lld\n",
                view == View::kLeft ? "left" : "right", isolated, recall, rms, false_detections,
                static_cast<long long>(detections.TotalCount()));
    EXPECT_GT(isolated, 500);
    EXPECT_GE(recall, 0.995);
    EXPECT_LT(rms, 0.3);
    EXPECT_LT(false_rate, 0.001);
  }
}

}  // namespace
}  // namespace swarmtrack
