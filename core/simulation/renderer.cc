#include "core/simulation/renderer.h"

#include "core/base/error.h"
#include "core/simulation/random.h"

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

constexpr uint64_t kRenderStream = 40;  // + view; index = frame

// Area of the pixel centred on (px, py) covered by the disc, in [0, 1].
double DiscCoverage(double cx, double cy, double r, int px, int py, int samples) {
  const double y0 = py - 0.5, y1 = py + 0.5;
  double covered = 0;
  for (int k = 0; k < samples; ++k) {
    const double dx = px - 0.5 + (k + 0.5) / samples - cx;
    if (std::abs(dx) >= r) continue;
    const double half = std::sqrt(r * r - dx * dx);
    const double low = std::max(y0, cy - half), high = std::min(y1, cy + half);
    if (high > low) covered += high - low;
  }
  return covered / samples;
}

}  // namespace

double ProjectedRadius(const Camera& camera, double radius, double depth) {
  return 0.5 * (camera.K(0, 0) + camera.K(1, 1)) * radius / depth;
}

cv::Mat RenderFrame(const Camera& camera, const std::vector<Eigen::Vector3d>& centers,
                    double object_radius, const RenderOptions& options, uint64_t noise_seed) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  ST_CHECK(camera.width > 0 && camera.height > 0, "RenderFrame needs a camera with an image size");
  const int width = camera.width, height = camera.height;
  // Fraction of light that reaches each pixel, 1 = background.
  std::vector<float> transmittance(static_cast<size_t>(width) * height, 1.0f);
  for (const Eigen::Vector3d& center : centers) {
    const double depth = camera.CamFromWorld(center).z();
    if (depth <= object_radius) continue;  // behind the camera or touching it
    const Eigen::Vector2d c = camera.Project(center);
    const double r = ProjectedRadius(camera, object_radius, depth);
    if (!std::isfinite(c.x()) || !std::isfinite(c.y()) || !std::isfinite(r)) continue;
    const int x_begin = std::max(0, static_cast<int>(std::floor(c.x() - r + 0.5)));
    const int x_end = std::min(width - 1, static_cast<int>(std::ceil(c.x() + r - 0.5)));
    const int y_begin = std::max(0, static_cast<int>(std::floor(c.y() - r + 0.5)));
    const int y_end = std::min(height - 1, static_cast<int>(std::ceil(c.y() + r - 0.5)));
    for (int y = y_begin; y <= y_end; ++y) {
      for (int x = x_begin; x <= x_end; ++x) {
        const double coverage = DiscCoverage(c.x(), c.y(), r, x, y, options.coverage_samples);
        if (coverage > 0) transmittance[static_cast<size_t>(y) * width + x] *= 1 - coverage;
      }
    }
  }
  cv::Mat image(height, width, CV_8UC1);
  Random noise(noise_seed);
  const double contrast = options.background_level - options.object_level;
  for (int y = 0; y < height; ++y) {
    uint8_t* row = image.ptr<uint8_t>(y);
    for (int x = 0; x < width; ++x) {
      double value =
          options.object_level + contrast * transmittance[static_cast<size_t>(y) * width + x];
      if (options.noise_sigma > 0) value += options.noise_sigma * noise.Normal();
      row[x] = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return image;
}

cv::Mat RenderSimulationFrame(const SimulationResult& result, const SimulationOptions& options,
                              int frame, View view) {
  ST_CHECK(frame >= 0 && frame < static_cast<int>(result.states.size()), "frame out of range");
  std::vector<Eigen::Vector3d> centers;
  centers.reserve(result.states[frame].size());
  for (const ObjectState& state : result.states[frame]) centers.push_back(state.position);
  const int view_index = view == View::kLeft ? 0 : 1;
  return RenderFrame(CameraOf(result.rig, view), centers, options.object_radius,
                     options.render_options,
                     StreamSeed(static_cast<uint64_t>(options.seed), kRenderStream + view_index,
                                static_cast<uint64_t>(frame)));
}

}  // namespace swarmtrack
