#include "core/calibration/rig_file_storage.h"

#include "core/base/error.h"
#include "core/io/csv.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace swarmtrack {
namespace {

constexpr char kMetric[] = "metric";
constexpr char kWeak[] = "weak";

[[noreturn]] void Fail(ErrorCode code, const std::string& key, const std::string& message) {
  throw Error(code, message, ErrorLocation{"", 0, key});
}

std::string SizeText(int64_t rows, int64_t cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

// Channels of an OpenCV matrix element type: "d" is 1, "3d" is 3.
int64_t Channels(const std::string& dt) {
  int64_t channels = 0;
  size_t i = 0;
  for (; i < dt.size() && i < 3 && std::isdigit(static_cast<unsigned char>(dt[i])); ++i) {
    channels = channels * 10 + (dt[i] - '0');
  }
  return i == 0 ? 1 : channels;
}

// Any-size matrix from an !!opencv-matrix map or a flat list of numbers
// (returned as one row). Throws when missing, malformed or not finite.
Eigen::MatrixXd ReadAnyMatrix(const StorageNode& map, const std::string& key,
                              const std::string& full_key, const std::string& expected) {
  if (!HasKey(map, key))
    Fail(ErrorCode::kValidation, full_key, "missing key: expected " + expected);
  const StorageNode& node = map[key];
  const StorageNode* elements = &node;
  Eigen::Index rows = 1;
  Eigen::Index cols = static_cast<Eigen::Index>(node.size());
  if (node.IsMap()) {
    const StorageNode& rows_node = node["rows"];
    const StorageNode& cols_node = node["cols"];
    const StorageNode& dt_node = node["dt"];
    const StorageNode& data_node = node["data"];
    // XML holds a one-element list as a bare number.
    const bool data_ok = data_node.IsSeq() || data_node.IsNumber();
    if (!rows_node.IsInt() || !cols_node.IsInt() || !dt_node.IsString() || !data_ok) {
      Fail(ErrorCode::kParse, full_key,
           "not a valid !!opencv-matrix: expected integer rows and cols, a dt type and a data "
           "list");
    }
    const int64_t count = data_node.IsSeq() ? static_cast<int64_t>(data_node.size()) : 1;
    const int64_t channels = Channels(dt_node.AsString());
    const int64_t file_rows = rows_node.AsInt();
    const int64_t file_cols = cols_node.AsInt();
    // Checked before multiplying: a corrupt size must not overflow.
    if (file_rows <= 0 || file_cols <= 0 || channels <= 0 || file_rows > count ||
        file_cols > count || channels > count || file_rows * file_cols * channels != count) {
      Fail(ErrorCode::kParse, full_key,
           "has " + std::to_string(count) + " data elements, but rows x cols = " +
               SizeText(file_rows, file_cols) +
               (channels != 1 ? " with " + std::to_string(channels) + " channels" : ""));
    }
    if (channels != 1) {
      Fail(ErrorCode::kParse, full_key, "a multi-channel matrix: expected " + expected);
    }
    rows = static_cast<Eigen::Index>(file_rows);
    cols = static_cast<Eigen::Index>(file_cols);
    elements = &data_node;
  } else if (!node.IsSeq()) {
    Fail(ErrorCode::kParse, full_key,
         std::string("found ") + node.KindName() + ", expected " + expected +
             " (!!opencv-matrix or a list of numbers)");
  }
  Eigen::MatrixXd matrix(rows, cols);
  for (Eigen::Index index = 0; index < rows * cols; ++index) {
    const StorageNode& element =
        elements->IsSeq() ? (*elements)[static_cast<size_t>(index)] : *elements;
    if (!element.IsNumber()) {
      Fail(ErrorCode::kParse, full_key,
           "element " + std::to_string(index) + " is " + element.KindName() +
               ", expected a number");
    }
    matrix(index / cols, index % cols) = element.AsReal();  // data is row-major
  }
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
      if (!std::isfinite(matrix(r, c))) {
        Fail(ErrorCode::kValidation, full_key,
             "non-finite number " + FormatDouble(matrix(r, c)) + " at [" + std::to_string(r) + "," +
                 std::to_string(c) + "]");
      }
    }
  }
  return matrix;
}

cv::Mat ToMat(const Eigen::MatrixXd& matrix) {
  cv::Mat mat(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), CV_64F);
  for (int r = 0; r < mat.rows; ++r) {
    for (int c = 0; c < mat.cols; ++c) mat.at<double>(r, c) = matrix(r, c);
  }
  return mat;
}

// Reads a camera; a weak camera only has a name and an image size.
Camera ReadCamera(const StorageNode& node, bool metric, const Camera& default_value,
                  const std::string& prefix) {
  if (!node.IsMap()) {
    Fail(ErrorCode::kParse, prefix.empty() ? std::string() : prefix.substr(0, prefix.size() - 1),
         std::string("found ") + node.KindName() + ", expected a map of camera keys");
  }
  Camera camera;
  camera.name = HasKey(node, "name") ? ReadStringKey(node, "name", prefix) : default_value.name;
  camera.width = ReadIntKey(node, "image_width", prefix);
  camera.height = ReadIntKey(node, "image_height", prefix);
  if (!metric) return camera;
  camera.K = ReadMatrixKey(node, "K", 3, 3, prefix);
  camera.dist = HasKey(node, "dist") ? ReadDistortionKey(node, "dist", prefix) : default_value.dist;
  camera.R = ReadMatrixKey(node, "R", 3, 3, prefix);
  camera.t = ReadMatrixKey(node, "t", 3, 1, prefix);
  return camera;
}

void WriteCamera(cv::FileStorage& fs, const std::string& name, const Camera& camera, bool metric) {
  fs.startWriteStruct(name, cv::FileNode::MAP);
  cv::write(fs, "name", camera.name);
  cv::write(fs, "image_width", camera.width);
  cv::write(fs, "image_height", camera.height);
  if (metric) {
    cv::write(fs, "K", ToMat(camera.K));
    cv::write(fs, "dist", ToMat(camera.dist.transpose()));
    cv::write(fs, "R", ToMat(camera.R));
    cv::write(fs, "t", ToMat(camera.t));
  }
  fs.endWriteStruct();
}

}  // namespace

bool HasKey(const StorageNode& map, const std::string& key) {
  return map.IsMap() && !map[key].IsNone();
}

Eigen::MatrixXd ReadMatrixKey(const StorageNode& map, const std::string& key, int rows, int cols,
                              const std::string& key_prefix) {
  const std::string full_key = key_prefix + key;
  const std::string expected = "a " + SizeText(rows, cols) + " matrix";
  Eigen::MatrixXd matrix = ReadAnyMatrix(map, key, full_key, expected);
  const bool from_list = map[key].IsSeq();
  if (from_list && matrix.size() == rows * cols) {
    // Lists are row-major.
    Eigen::MatrixXd shaped(rows, cols);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) shaped(r, c) = matrix(0, r * cols + c);
    }
    return shaped;
  }
  const bool is_vector = rows == 1 || cols == 1;
  if (is_vector && matrix.size() == rows * cols && (matrix.rows() == 1 || matrix.cols() == 1)) {
    // Vectors are accepted in either orientation, as OpenCV writes both.
    return Eigen::Map<const Eigen::MatrixXd>(matrix.data(), rows, cols);
  }
  if (matrix.rows() != rows || matrix.cols() != cols) {
    Fail(ErrorCode::kValidation, full_key,
         "wrong size: expected " + expected + ", found " +
             (from_list
                  ? "a list of " + std::to_string(matrix.size()) + " numbers"
                  : "a " +
                        SizeText(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols())) +
                        " matrix"));
  }
  return matrix;
}

Vector5d ReadDistortionKey(const StorageNode& map, const std::string& key,
                           const std::string& key_prefix) {
  const std::string full_key = key_prefix + key;
  const Eigen::MatrixXd matrix =
      ReadAnyMatrix(map, key, full_key, "a 1x5 distortion vector (k1 k2 p1 p2 k3)");
  const Eigen::Index count = matrix.size();
  if ((matrix.rows() != 1 && matrix.cols() != 1) || count < 4) {
    Fail(ErrorCode::kValidation, full_key,
         "wrong size: expected a 1x5 distortion vector (k1 k2 p1 p2 k3), found a " +
             SizeText(static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols())) +
             " matrix");
  }
  const Eigen::Map<const Eigen::VectorXd> values(matrix.data(), count);
  if (count > 5 && (values.tail(count - 5).array() != 0.0).any()) {
    Fail(ErrorCode::kValidation, full_key,
         "has " + std::to_string(count) +
             " coefficients with non-zero terms beyond k3: only the 5-parameter model "
             "(k1 k2 p1 p2 k3) is supported");
  }
  Vector5d dist = Vector5d::Zero();
  dist.head(std::min<Eigen::Index>(count, 5)) = values.head(std::min<Eigen::Index>(count, 5));
  return dist;
}

int ReadIntKey(const StorageNode& map, const std::string& key, const std::string& key_prefix) {
  const std::string full_key = key_prefix + key;
  if (!HasKey(map, key)) Fail(ErrorCode::kValidation, full_key, "missing key: expected an integer");
  const StorageNode& node = map[key];
  if (node.IsInt()) {
    if (std::abs(node.AsInt()) <= std::numeric_limits<int>::max()) {
      return static_cast<int>(node.AsInt());
    }
    Fail(ErrorCode::kParse, full_key,
         "found " + std::to_string(node.AsInt()) + ", expected an integer that fits 32 bits");
  }
  if (node.IsReal()) {
    const double value = node.AsReal();
    if (std::isfinite(value) && value == std::floor(value) &&
        std::abs(value) <= std::numeric_limits<int>::max()) {
      return static_cast<int>(value);
    }
    Fail(ErrorCode::kParse, full_key, "found " + FormatDouble(value) + ", expected an integer");
  }
  Fail(ErrorCode::kParse, full_key,
       std::string("found ") + node.KindName() + ", expected an integer");
}

std::string ReadStringKey(const StorageNode& map, const std::string& key,
                          const std::string& key_prefix) {
  const std::string full_key = key_prefix + key;
  if (!HasKey(map, key)) Fail(ErrorCode::kValidation, full_key, "missing key: expected a string");
  const StorageNode& node = map[key];
  if (!node.IsString()) {
    Fail(ErrorCode::kParse, full_key,
         std::string("found ") + node.KindName() + ", expected a string");
  }
  return node.AsString();
}

void write(cv::FileStorage& fs, const std::string& name, const Camera& camera) {
  WriteCamera(fs, name, camera, /*metric=*/true);
}

void read(const StorageNode& node, Camera& camera, const Camera& default_value) {
  if (node.IsNone()) {
    camera = default_value;
    return;
  }
  camera = ReadCamera(node, /*metric=*/true, default_value, "");
}

void write(cv::FileStorage& fs, const std::string& name, const StereoRig& rig) {
  if (!name.empty()) fs.startWriteStruct(name, cv::FileNode::MAP);
  cv::write(fs, "version", kRigFormatVersion);
  cv::write(fs, "units", rig.units);
  cv::write(fs, "calibration", std::string(rig.weak ? kWeak : kMetric));
  fs.startWriteStruct("cameras", cv::FileNode::SEQ);
  WriteCamera(fs, "", rig.left, rig.HasMetric());
  WriteCamera(fs, "", rig.right, rig.HasMetric());
  fs.endWriteStruct();
  if (rig.weak) cv::write(fs, "F", ToMat(rig.F));
  if (!name.empty()) fs.endWriteStruct();
}

void read(const StorageNode& node, StereoRig& rig, const StereoRig& default_value) {
  if (node.IsNone()) {
    rig = default_value;
    return;
  }
  if (!node.IsMap()) {
    Fail(ErrorCode::kParse, "",
         std::string("found ") + node.KindName() +
             ", expected a map of rig keys at the top level");
  }
  const int version = HasKey(node, "version") ? ReadIntKey(node, "version") : kRigFormatVersion;
  if (version < 1 || version > kRigFormatVersion) {
    Fail(ErrorCode::kUnsupportedVersion, "version",
         "rig format version " + std::to_string(version) +
             " is not supported (this build reads 1.." + std::to_string(kRigFormatVersion) + ")");
  }
  StereoRig result;
  result.units = HasKey(node, "units") ? ReadStringKey(node, "units") : default_value.units;
  const std::string calibration =
      HasKey(node, "calibration") ? ReadStringKey(node, "calibration") : kMetric;
  if (calibration != kMetric && calibration != kWeak) {
    Fail(ErrorCode::kValidation, "calibration",
         "found \"" + calibration + "\", expected \"metric\" or \"weak\"");
  }
  result.weak = calibration == kWeak;
  if (!HasKey(node, "cameras")) {
    Fail(ErrorCode::kValidation, "cameras", "missing key: expected a list of two cameras");
  }
  const StorageNode& cameras = node["cameras"];
  if (!cameras.IsSeq() || cameras.size() != 2) {
    Fail(ErrorCode::kValidation, "cameras",
         cameras.IsSeq()
             ? "found " + std::to_string(cameras.size()) +
                   " cameras, expected exactly 2 (left, then right)"
             : std::string("found ") + cameras.KindName() + ", expected a list of two cameras");
  }
  for (int i = 0; i < 2; ++i) {
    Camera default_camera;
    default_camera.name = i == 0 ? "left" : "right";
    result.camera(i) = ReadCamera(cameras[static_cast<size_t>(i)], result.HasMetric(), default_camera,
                                  "cameras[" + std::to_string(i) + "].");
  }
  if (result.weak) {
    result.F = ReadMatrixKey(node, "F", 3, 3);
    if (result.F.norm() > 0.0) result.F /= result.F.norm();
  } else {
    result.UpdateFundamental();
  }
  rig = result;
}

}  // namespace swarmtrack
