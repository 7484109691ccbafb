#pragma once

#include "core/calibration/board.h"
#include "core/geometry/stereo_rig.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace swarmtrack {

// Where a calibration board is: board coordinates (ObjectPoints() frame) to world.
struct BoardPose {
  Eigen::Matrix3d world_from_board_R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d world_from_board_t = Eigen::Vector3d::Zero();
};

struct BoardImageOptions {
  int light = 220;           // gray level of white squares and the margin
  int dark = 30;             // gray level of black squares and circles
  double blur_sigma = 0.6;   // optical blur in pixels, before noise
  double noise_sigma = 2.0;  // Gaussian sensor noise in gray levels
};

// Draws the board as one camera sees it, with the camera's lens distortion:
// 8-bit gray images of the camera's size, anti-aliased (rendered at twice
// the size). The texture and the distortion map are made once, here.
class BoardImageRenderer {
 public:
  BoardImageRenderer(Camera camera, BoardSpec board, BoardImageOptions options = {});
  // Noise from `noise_seed`: the same pose and seed give the same image.
  cv::Mat Render(const BoardPose& pose, uint64_t noise_seed) const;

 private:
  Camera camera_;
  BoardSpec board_;
  BoardImageOptions options_;
  cv::Mat texture_;
  double texture_x0_ = 0, texture_y0_ = 0;  // board coordinates of the texture's corner
  cv::Mat
      distortion_map_;  // doubled distorted pixel -> doubled ideal pixel; empty without distortion
};

// `count` random board poses in front of the rig, tilted up to `max_tilt_deg`
// about both board axes, each with every board point at least `margin_px`
// inside both images. Deterministic per seed.
std::vector<BoardPose> RandomBoardPoses(const StereoRig& rig, const BoardSpec& board, int count,
                                        double max_tilt_deg, uint64_t seed, double margin_px = 20);

// The board's points as a camera sees them (distorted pixels), in ObjectPoints() order.
std::vector<cv::Point2f> ProjectBoard(const Camera& camera, const BoardSpec& board,
                                      const BoardPose& pose);

// Writes left/NNNN.png and right/NNNN.png under `folder` (created), one
// frame per pose: a calibration recording for tests and the demo.
void WriteBoardImageFolders(const std::string& folder, const StereoRig& rig, const BoardSpec& board,
                            const std::vector<BoardPose>& poses, const BoardImageOptions& options,
                            uint64_t seed);

}  // namespace swarmtrack
