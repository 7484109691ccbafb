#pragma once

#include "core/calibration/storage_tree.h"
#include "core/geometry/stereo_rig.h"

#include <Eigen/Core>
#include <opencv2/core/persistence.hpp>

#include <string>

namespace swarmtrack {

// The OpenCV FileStorage idiom for the geometry types: write() with
// cv::FileStorage (`fs << "key" << camera`), where we control the content, and
// read() from a StorageNode tree (storage_tree.h), whose parsers are made for
// untrusted files. These are free functions rather than members because
// core/geometry stays OpenCV-free.
//
// read() takes defaults for missing optional nodes (name, dist, units,
// version) and throws Error for missing required keys, wrong matrix sizes,
// wrong types and non-finite numbers, with ErrorLocation::key relative to
// `node` ("K", "cameras[1].R"). It applies no semantic rules: those are in
// ValidateRig (rig_io.h), called by ReadRig after read().
void write(cv::FileStorage& fs, const std::string& name, const Camera& camera);
void read(const StorageNode& node, Camera& camera, const Camera& default_value);
// Writes the native rig keys (version, units, calibration, cameras, F for weak
// rigs) into the current map of `fs`; `name` must be empty at the top level.
void write(cv::FileStorage& fs, const std::string& name, const StereoRig& rig);
void read(const StorageNode& node, StereoRig& rig, const StereoRig& default_value);

// The native rig format version that write() produces.
constexpr int kRigFormatVersion = 1;

// Typed node access with located errors (ErrorLocation::key = key); used by
// the importers of other calibration formats too.
bool HasKey(const StorageNode& map, const std::string& key);
// A rows x cols matrix stored as !!opencv-matrix or as a flat row-major
// sequence of numbers. Throws when missing, of another size or not finite.
Eigen::MatrixXd ReadMatrixKey(const StorageNode& map, const std::string& key, int rows, int cols,
                              const std::string& key_prefix = "");
// OpenCV distortion vector of 4, 5 or more coefficients (1xN or Nx1); the
// coefficients beyond k3 (rational / thin-prism / tilt models) must be zero.
Vector5d ReadDistortionKey(const StorageNode& map, const std::string& key,
                           const std::string& key_prefix = "");
int ReadIntKey(const StorageNode& map, const std::string& key, const std::string& key_prefix = "");
std::string ReadStringKey(const StorageNode& map, const std::string& key,
                          const std::string& key_prefix = "");

}  // namespace swarmtrack
