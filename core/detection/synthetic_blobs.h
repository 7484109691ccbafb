#pragma once

#include "core/detection/blob_detector.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace swarmtrack {

// Synthetic camera frames with known blob centres, for detection tests and
// benchmarks: anti-aliased discs (exact area coverage by supersampling) on a
// background with a gradient and static spots, plus Gaussian noise.
// Levels are fractions of the full scale, so 8- and 16-bit frames match.
struct SyntheticFrameOptions {
  cv::Size size{800, 800};                      // image size, pixels
  int depth = CV_8U;                            // CV_8U or CV_16U
  Polarity polarity = Polarity::kDarkOnBright;  // discs darker or brighter
  int blob_count = 100;                         // discs per frame
  double radius = 2.5;                          // disc radius, pixels
  double background_level = 0.78;               // mean background, fraction of full scale
  double gradient = 0.08;                       // background change across the image width
  int static_spots = 6;                         // motionless blobs the background model must absorb
  double contrast = 0.63;          // disc contrast at full coverage (200 -> 40 at 8 bit)
  double noise_sigma = 2.0 / 255;  // Gaussian noise, fraction of full scale
  double touching_fraction = 0.1;  // fraction of discs placed touching the previous one
  double isolation_distance = 12;  // a disc is isolated when no other is this close
  int margin = 6;                  // distance of disc centres from the border, pixels

  std::vector<std::string> Validate() const;
};

struct SyntheticBlob {
  double x = 0;  // true centre, pixels (centre of the top-left pixel is 0, 0)
  double y = 0;
  bool isolated = false;  // no other disc within isolation_distance
  int touching = -1;      // index of the disc this one was placed against, or -1
};

struct SyntheticFrame {
  cv::Mat image;  // one channel, options.depth
  std::vector<SyntheticBlob> blobs;
};

// One frame; the same seed gives the same frame. Static spots depend only on
// `static_seed`, so the frames of one sequence share their background.
SyntheticFrame RenderSyntheticFrame(const SyntheticFrameOptions& options, uint64_t seed,
                                    uint64_t static_seed = 7);

// Frames seed, seed + 1, ... sharing one static background.
std::vector<SyntheticFrame> RenderSyntheticSequence(const SyntheticFrameOptions& options,
                                                    int frame_count, uint64_t seed);

// Fraction of the pixel [x-0.5, x+0.5] x [y-0.5, y+0.5] inside the disc,
// from `samples` x `samples` sub-pixel points (exact for fully in or out pixels).
double DiscCoverage(int x, int y, double centre_x, double centre_y, double radius, int samples);

}  // namespace swarmtrack
