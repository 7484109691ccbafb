#pragma once

#include "core/geometry/stereo_rig.h"

#include <string>
#include <vector>

namespace swarmtrack {

// Reads any supported calibration (docs/calibration-formats.md); detects the
// format from the content: native rig.yml/.xml (`cameras`), OpenCV stereo
// (`M1 D1 M2 D2 R T`), projection matrices (`P1 P2`), or F-only (`F`). A
// .csv file is DLT coefficients, which carry no image size: ReadRig rejects
// it with a message pointing to ImportDltCoefficients. Validates the result;
// throws Error naming the file and key. Never returns a half-filled rig.
StereoRig ReadRig(const std::string& path);
// Native format, cv::FileStorage YAML (XML or JSON for a .xml or .json path);
// atomic (write temp, rename). Throws Error(kIo) on failure.
void WriteRig(const std::string& path, const StereoRig& rig);

// Image size keys accepted by the three importers below: image_width and
// image_height (both cameras), or image_width1 image_height1 image_width2
// image_height2 (per camera), or imageSize / image_size as [width, height].

// OpenCV stereo calibration output: M1 D1 M2 D2 (3x3, 1x5) R (3x3 or a
// Rodrigues 3-vector) T (3x1) and an image size; the left camera is the world
// frame. When extrinsics_path is given, keys missing from `path` are taken from it.
StereoRig ImportOpenCvStereo(const std::string& path, const std::string& extrinsics_path = "");
// P1 P2 (3x4, any scale), optional D1 D2, and an image size.
StereoRig ImportProjectionMatrices(const std::string& path);
// easyWand / Argus / DLTdv 11-coefficient CSV: 11 rows, one column per
// camera (first two used), optional header row. Image origin bottom-left.
StereoRig ImportDltCoefficients(const std::string& csv_path, int width, int height);
// Weak calibration: F (3x3, rank 2, x_right^T F x_left = 0 on undistorted
// pixels, any scale) and an image size.
StereoRig ImportWeakCalibration(const std::string& path);

// Problems of a rig in words, each starting with the native key it concerns
// ("cameras[1].R: ..."); empty = valid.
std::vector<std::string> ValidateRig(const StereoRig& rig);

}  // namespace swarmtrack
