#include "core/detection/synthetic_blobs.h"

#include "core/base/error.h"
#include "core/io/csv.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace swarmtrack {
namespace {

constexpr int kCoverageSamples = 16;
constexpr double kPi = 3.14159265358979323846;

// Adds `amount` x coverage of a disc to a float image, clipped to the image.
void AddDisc(double centre_x, double centre_y, double radius, float amount, cv::Mat* image) {
  const int left = std::max(0, static_cast<int>(std::floor(centre_x - radius - 0.5)));
  const int right = std::min(image->cols - 1, static_cast<int>(std::ceil(centre_x + radius + 0.5)));
  const int top = std::max(0, static_cast<int>(std::floor(centre_y - radius - 0.5)));
  const int bottom =
      std::min(image->rows - 1, static_cast<int>(std::ceil(centre_y + radius + 0.5)));
  for (int y = top; y <= bottom; ++y) {
    float* row = image->ptr<float>(y);
    for (int x = left; x <= right; ++x) {
      const double coverage = DiscCoverage(x, y, centre_x, centre_y, radius, kCoverageSamples);
      row[x] += static_cast<float>(amount * coverage);
    }
  }
}

}  // namespace

std::vector<std::string> SyntheticFrameOptions::Validate() const {
  std::vector<std::string> problems;
  if (size.width < 16 || size.height < 16) problems.push_back("the image must be >= 16x16");
  if (depth != CV_8U && depth != CV_16U) problems.push_back("depth must be CV_8U or CV_16U");
  if (blob_count < 0) problems.push_back("blob count must be >= 0");
  if (!(radius > 0.3 && radius < 50)) problems.push_back("radius must be in (0.3, 50) pixels");
  if (!(contrast > 0 && contrast <= 1)) problems.push_back("contrast must be in (0, 1]");
  if (!(noise_sigma >= 0)) problems.push_back("noise sigma must be >= 0");
  if (!(touching_fraction >= 0 && touching_fraction <= 1)) {
    problems.push_back("touching fraction must be in [0, 1]");
  }
  if (margin < 0 || 2 * margin >= std::min(size.width, size.height)) {
    problems.push_back("margin must be >= 0 and leave room for blobs");
  }
  return problems;
}

double DiscCoverage(int x, int y, double centre_x, double centre_y, double radius, int samples) {
  // Nearest and farthest points of the pixel square from the centre.
  const double dx = std::abs(x - centre_x);
  const double dy = std::abs(y - centre_y);
  const double near_x = std::max(0.0, dx - 0.5);
  const double near_y = std::max(0.0, dy - 0.5);
  if (near_x * near_x + near_y * near_y >= radius * radius) return 0;
  const double far_x = dx + 0.5;
  const double far_y = dy + 0.5;
  if (far_x * far_x + far_y * far_y <= radius * radius) return 1;
  int inside = 0;
  for (int j = 0; j < samples; ++j) {
    const double sample_y = y - 0.5 + (j + 0.5) / samples - centre_y;
    for (int i = 0; i < samples; ++i) {
      const double sample_x = x - 0.5 + (i + 0.5) / samples - centre_x;
      if (sample_x * sample_x + sample_y * sample_y <= radius * radius) ++inside;
    }
  }
  return static_cast<double>(inside) / (samples * samples);
}

SyntheticFrame RenderSyntheticFrame(const SyntheticFrameOptions& options, uint64_t seed,
                                    uint64_t static_seed) {
  const auto problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  const double sign = options.polarity == Polarity::kDarkOnBright ? -1.0 : 1.0;
  const double base = options.polarity == Polarity::kDarkOnBright ? options.background_level
                                                                  : 1.0 - options.background_level;

  // Background: a horizontal gradient and motionless spots.
  cv::Mat image(options.size, CV_32F);
  for (int y = 0; y < image.rows; ++y) {
    float* row = image.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      row[x] = static_cast<float>(base + options.gradient * (x / (image.cols - 1.0) - 0.5));
    }
  }
  std::mt19937_64 static_random(static_seed);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < options.static_spots; ++k) {
    AddDisc(unit(static_random) * image.cols, unit(static_random) * image.rows, 3 * options.radius,
            static_cast<float>(sign * 0.3 * options.contrast), &image);
  }

  // Discs: uniform positions, some placed against the previous one to merge.
  std::mt19937_64 random(seed);
  const double margin = options.margin;
  std::uniform_real_distribution<double> along_x(margin, options.size.width - 1 - margin);
  std::uniform_real_distribution<double> along_y(margin, options.size.height - 1 - margin);
  std::uniform_real_distribution<double> angle(0, 2 * kPi);
  SyntheticFrame frame;
  for (int k = 0; k < options.blob_count; ++k) {
    SyntheticBlob blob;
    if (!frame.blobs.empty() && unit(random) < options.touching_fraction) {
      const SyntheticBlob& neighbour = frame.blobs.back();
      blob.touching = static_cast<int>(frame.blobs.size()) - 1;
      const double direction = angle(random);
      // Touching edges: the two discs form one blob, as the simulator merges
      // centres closer than a blob diameter.
      const double distance = 2 * options.radius;
      blob.x = std::clamp(neighbour.x + distance * std::cos(direction), margin,
                          options.size.width - 1 - margin);
      blob.y = std::clamp(neighbour.y + distance * std::sin(direction), margin,
                          options.size.height - 1 - margin);
    } else {
      blob.x = along_x(random);
      blob.y = along_y(random);
    }
    frame.blobs.push_back(blob);
  }
  const double isolation_squared = options.isolation_distance * options.isolation_distance;
  for (SyntheticBlob& blob : frame.blobs) {
    blob.isolated = true;
    for (const SyntheticBlob& other : frame.blobs) {
      if (&other == &blob) continue;
      const double dx = other.x - blob.x;
      const double dy = other.y - blob.y;
      if (dx * dx + dy * dy < isolation_squared) {
        blob.isolated = false;
        break;
      }
    }
  }
  // Overlapping discs do not darken twice: accumulate coverage, then clip.
  cv::Mat coverage = cv::Mat::zeros(options.size, CV_32F);
  for (const SyntheticBlob& blob : frame.blobs) {
    AddDisc(blob.x, blob.y, options.radius, 1.0f, &coverage);
  }
  cv::min(coverage, 1.0, coverage);
  image += coverage * (sign * options.contrast);

  if (options.noise_sigma > 0) {
    cv::Mat noise(options.size, CV_32F);
    cv::RNG noise_random(seed * 2654435761u + 1);
    noise_random.fill(noise, cv::RNG::NORMAL, 0, options.noise_sigma);
    image += noise;
  }
  const double full_scale = FullScale(options.depth);
  image.convertTo(frame.image, options.depth, full_scale);  // rounds and saturates
  return frame;
}

std::vector<SyntheticFrame> RenderSyntheticSequence(const SyntheticFrameOptions& options,
                                                    int frame_count, uint64_t seed) {
  std::vector<SyntheticFrame> frames;
  frames.reserve(frame_count);
  for (int k = 0; k < frame_count; ++k) frames.push_back(RenderSyntheticFrame(options, seed + k));
  return frames;
}

}  // namespace swarmtrack
