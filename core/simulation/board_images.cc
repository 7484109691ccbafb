#include "core/simulation/board_images.h"

#include "core/base/error.h"
#include "core/simulation/random.h"

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace swarmtrack {
namespace {

constexpr int kTexturePixelsPerSquare = 48;
constexpr int kMarginSquares = 1;  // white border around the pattern, in squares

// Board-plane extent of the texture: the pattern plus a white border.
double TextureOrigin(const BoardSpec& board) { return -(1 + kMarginSquares) * board.square_size; }

cv::Mat MakeTexture(const BoardSpec& board, const BoardImageOptions& options) {
  const double s = board.square_size;
  const int p = kTexturePixelsPerSquare;
  // Chessboard squares span [-s, columns * s] x [-s, rows * s]: inner corners at multiples of s.
  const int extra = board.pattern == BoardPattern::kAsymmetricCircles ? board.columns : 0;
  const int width_squares = board.columns + extra + 1 + 2 * kMarginSquares;
  const int height_squares = board.rows + 1 + 2 * kMarginSquares;
  cv::Mat texture(height_squares * p, width_squares * p, CV_8U, cv::Scalar(options.light));
  const int offset = (1 + kMarginSquares) * p;  // texture pixel of board coordinate 0
  if (board.pattern == BoardPattern::kChessboard) {
    for (int j = -1; j < board.rows; ++j) {
      for (int i = -1; i < board.columns; ++i) {
        if ((i + j + 2) % 2 != 0) continue;
        cv::rectangle(texture, cv::Rect(offset + i * p, offset + j * p, p, p),
                      cv::Scalar(options.dark), cv::FILLED);
      }
    }
  } else {
    constexpr int kShift = 4;  // circle centres with 1/16 pixel precision
    for (const cv::Point3f& point : board.ObjectPoints()) {
      const double u = offset + point.x / s * p - 0.5, v = offset + point.y / s * p - 0.5;
      cv::circle(
          texture,
          cv::Point(static_cast<int>(std::lround(u * 16)), static_cast<int>(std::lround(v * 16))),
          static_cast<int>(p * 0.3 * 16), cv::Scalar(options.dark), cv::FILLED, cv::LINE_AA,
          kShift);
    }
  }
  return texture;
}

void CameraFromBoard(const Camera& camera, const BoardPose& pose, Eigen::Matrix3d* R,
                     Eigen::Vector3d* t) {
  *R = camera.R * pose.world_from_board_R;
  *t = camera.R * pose.world_from_board_t + camera.t;
}

Eigen::Vector3d BoardToWorld(const BoardPose& pose, const cv::Point3f& point) {
  return pose.world_from_board_R * Eigen::Vector3d(point.x, point.y, point.z) +
         pose.world_from_board_t;
}

}  // namespace

std::vector<cv::Point2f> ProjectBoard(const Camera& camera, const BoardSpec& board,
                                      const BoardPose& pose) {
  std::vector<cv::Point2f> pixels;
  for (const cv::Point3f& point : board.ObjectPoints()) {
    const Eigen::Vector2d pixel = camera.Project(BoardToWorld(pose, point));
    pixels.emplace_back(static_cast<float>(pixel.x()), static_cast<float>(pixel.y()));
  }
  return pixels;
}

BoardImageRenderer::BoardImageRenderer(Camera camera, BoardSpec board, BoardImageOptions options)
    : camera_(std::move(camera)), board_(std::move(board)), options_(options) {
  texture_ = MakeTexture(board_, options_);
  texture_x0_ = texture_y0_ = TextureOrigin(board_);
  if (!camera_.HasDistortion()) return;
  const cv::Size doubled(camera_.width * 2, camera_.height * 2);
  std::vector<cv::Point2f> grid;
  grid.reserve(static_cast<size_t>(doubled.area()));
  for (int y = 0; y < doubled.height; ++y) {
    for (int x = 0; x < doubled.width; ++x) {
      grid.emplace_back((x + 0.5f) / 2 - 0.5f, (y + 0.5f) / 2 - 0.5f);
    }
  }
  cv::Mat K, D;
  cv::eigen2cv(camera_.K, K);
  cv::eigen2cv(Eigen::Matrix<double, 1, 5>(camera_.dist.transpose()), D);
  std::vector<cv::Point2f> ideal;
  cv::undistortPoints(grid, ideal, K, D, cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));
  distortion_map_ = cv::Mat(doubled, CV_32FC2);
  for (int y = 0; y < doubled.height; ++y) {
    cv::Vec2f* row = distortion_map_.ptr<cv::Vec2f>(y);
    const cv::Point2f* source = &ideal[static_cast<size_t>(y) * doubled.width];
    for (int x = 0; x < doubled.width; ++x) {
      row[x] = cv::Vec2f(2 * source[x].x + 0.5f, 2 * source[x].y + 0.5f);
    }
  }
}

cv::Mat BoardImageRenderer::Render(const BoardPose& pose, uint64_t noise_seed) const {
  const double texel = board_.square_size / kTexturePixelsPerSquare;
  Eigen::Matrix3d from_texture;
  from_texture << texel, 0, texture_x0_ + 0.5 * texel, 0, texel, texture_y0_ + 0.5 * texel, 0, 0, 1;
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  CameraFromBoard(camera_, pose, &R, &t);
  Eigen::Matrix3d plane;
  plane << R.col(0), R.col(1), t;
  Eigen::Matrix3d twice;  // ideal pixel -> pixel of the doubled image (centres stay centres)
  twice << 2, 0, 0.5, 0, 2, 0.5, 0, 0, 1;
  cv::Mat H;
  cv::eigen2cv(Eigen::Matrix3d(twice * camera_.K * plane * from_texture), H);
  const cv::Size doubled(camera_.width * 2, camera_.height * 2);
  cv::Mat ideal;
  cv::warpPerspective(texture_, ideal, H, doubled, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(options_.light));
  cv::Mat distorted = ideal;
  if (!distortion_map_.empty()) {
    cv::remap(ideal, distorted, distortion_map_, cv::noArray(), cv::INTER_LINEAR,
              cv::BORDER_CONSTANT, cv::Scalar(options_.light));
  }
  cv::Mat image;
  cv::resize(distorted, image, cv::Size(camera_.width, camera_.height), 0, 0, cv::INTER_AREA);
  cv::Mat signal;
  image.convertTo(signal, CV_32F);
  if (options_.blur_sigma > 0) {
    cv::GaussianBlur(signal, signal, cv::Size(0, 0), options_.blur_sigma);
  }
  if (options_.noise_sigma > 0) {
    cv::Mat noise(signal.size(), CV_32F);
    cv::RNG rng(noise_seed);  // OpenCV's generator is fixed and seeded: reproducible images
    rng.fill(noise, cv::RNG::NORMAL, 0, options_.noise_sigma);
    signal += noise;
  }
  signal.convertTo(image, CV_8U);  // rounds and saturates
  return image;
}

std::vector<BoardPose> RandomBoardPoses(const StereoRig& rig, const BoardSpec& board, int count,
                                        double max_tilt_deg, uint64_t seed, double margin_px) {
  Random random(seed);
  const Eigen::Vector3d center = (rig.left.Center() + rig.right.Center()) / 2;
  const Eigen::Vector3d forward =
      (rig.left.R.row(2).transpose() + rig.right.R.row(2).transpose()).normalized();
  // Place the board at the distance where it fills about half the view's width.
  const std::vector<cv::Point3f> object = board.ObjectPoints();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e30), high = -low;
  for (const cv::Point3f& point : object) {
    low = low.cwiseMin(Eigen::Vector3d(point.x, point.y, 0));
    high = high.cwiseMax(Eigen::Vector3d(point.x, point.y, 0));
  }
  const double board_width = (high - low).x() + 2 * board.square_size;
  const double distance = rig.left.K(0, 0) * board_width / (0.5 * rig.left.width);
  const Eigen::Vector3d board_center_offset = (low + high) / 2;
  const double tilt = max_tilt_deg * M_PI / 180;
  // Untilted, the board faces both cameras alike: z along their mean optical
  // axis, x along their mean x axis.
  const Eigen::Vector3d mean_x = rig.left.R.row(0).transpose() + rig.right.R.row(0).transpose();
  Eigen::Matrix3d facing;
  facing.col(2) = forward;
  facing.col(1) = forward.cross(mean_x).normalized();
  facing.col(0) = facing.col(1).cross(forward);
  std::vector<BoardPose> poses;
  for (int attempt = 0; attempt < 10000 && static_cast<int>(poses.size()) < count; ++attempt) {
    const Eigen::Matrix3d tilted =
        (Eigen::AngleAxisd(random.Uniform(-tilt, tilt), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(random.Uniform(-tilt, tilt), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(random.Uniform(-0.3, 0.3), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    BoardPose pose;
    pose.world_from_board_R = facing * tilted;
    const Eigen::Vector3d target =
        center + forward * distance * random.Uniform(0.85, 1.25) +
        facing * Eigen::Vector3d(random.Uniform(-0.25, 0.25), random.Uniform(-0.2, 0.2), 0) *
            distance;
    pose.world_from_board_t = target - pose.world_from_board_R * board_center_offset;
    bool inside = true;
    for (const Camera* camera : {&rig.left, &rig.right}) {
      for (const cv::Point3f& point : board.ObjectPoints()) {
        const Eigen::Vector3d world = BoardToWorld(pose, point);
        const Eigen::Vector2d pixel = camera->Project(world);
        const bool front_side = pose.world_from_board_R.col(2).dot(world - camera->Center()) > 0;
        inside = inside && front_side && camera->IsInFront(world) && pixel.x() >= margin_px &&
                 pixel.y() >= margin_px && pixel.x() < camera->width - margin_px &&
                 pixel.y() < camera->height - margin_px;
      }
    }
    if (inside) poses.push_back(pose);
  }
  if (static_cast<int>(poses.size()) < count) {
    throw Error(ErrorCode::kInvalidArgument,
                "could not place " + std::to_string(count) +
                    " boards inside both images: the board is too big for the views");
  }
  return poses;
}

void WriteBoardImageFolders(const std::string& folder, const StereoRig& rig, const BoardSpec& board,
                            const std::vector<BoardPose>& poses, const BoardImageOptions& options,
                            uint64_t seed) {
  namespace fs = std::filesystem;
  for (int view = 0; view < 2; ++view) {
    const fs::path directory = fs::path(folder) / (view == 0 ? "left" : "right");
    std::error_code error;
    fs::create_directories(directory, error);
    if (error) {
      throw Error(ErrorCode::kIo, "cannot create the folder: " + error.message(),
                  ErrorLocation{directory.string(), 0, ""});
    }
    const BoardImageRenderer renderer(rig.camera(view), board, options);
    for (size_t i = 0; i < poses.size(); ++i) {
      const cv::Mat image =
          renderer.Render(poses[i], StreamSeed(seed, static_cast<uint64_t>(view), i));
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04zu.png", i);
      const std::string path = (directory / name).string();
      if (!cv::imwrite(path, image)) {
        throw Error(ErrorCode::kIo, "cannot write the image", ErrorLocation{path, 0, ""});
      }
    }
  }
}

}  // namespace swarmtrack
