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
// Native format, cv::FileStorage YAML (XML when the path ends in .xml);
// atomic (write temp, rename). Throws Error(kIo) on failure.
void WriteRig(const std::string& path, const StereoRig& rig);

// OpenCV stereo calibration output: M1 D1 M2 D2 R T (+ image size keys). When
// extrinsics_path is given, keys missing from `path` are taken from it.
StereoRig ImportOpenCvStereo(const std::string& path, const std::string& extrinsics_path = "");
// P1 P2 (3x4), optional D1 D2, required image_width image_height.
StereoRig ImportProjectionMatrices(const std::string& path);
// easyWand / Argus / DLTdv 11-coefficient CSV: 11 rows, one column per
// camera (first two used), optional header row. Image origin bottom-left.
StereoRig ImportDltCoefficients(const std::string& csv_path, int width, int height);
// F (3x3, x_right^T F x_left = 0) and image sizes.
StereoRig ImportWeakCalibration(const std::string& path);

// Problems of a rig in words, each starting with the native key it concerns
// ("cameras[1].R: ..."); empty = valid.
std::vector<std::string> ValidateRig(const StereoRig& rig);

}  // namespace swarmtrack
