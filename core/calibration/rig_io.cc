#include "core/calibration/rig_io.h"

#include "core/base/error.h"
#include "core/calibration/rig_file_storage.h"
#include "core/geometry/projection.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace swarmtrack {
namespace {

// |R^T R - I| above this is not a rotation (the issue's bound).
constexpr double kRotationTolerance = 1e-6;
// Relative singular value below which F counts as rank deficient.
constexpr double kRankTolerance = 1e-6;
constexpr int kDltCoefficients = 11;

// The file keys that each rig field came from, so that problems name the key
// the user wrote (M2 rather than cameras[1].K).
struct RigKeys {
  std::array<std::string, 2> K, dist, R, t, width, height;
  std::string baseline, F, units;
};

RigKeys NativeKeys() {
  RigKeys keys;
  for (int i = 0; i < 2; ++i) {
    const std::string prefix = "cameras[" + std::to_string(i) + "].";
    keys.K[i] = prefix + "K";
    keys.dist[i] = prefix + "dist";
    keys.R[i] = prefix + "R";
    keys.t[i] = prefix + "t";
    keys.width[i] = prefix + "image_width";
    keys.height[i] = prefix + "image_height";
  }
  keys.baseline = "cameras";
  keys.F = "F";
  keys.units = "units";
  return keys;
}

struct Problem {
  std::string key;
  std::string message;
};

std::string VectorText(const Eigen::Vector3d& v) {
  return "(" + FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + ")";
}

void CheckFinite(const Eigen::MatrixXd& matrix, const std::string& key,
                 std::vector<Problem>* problems) {
  if (!matrix.allFinite()) problems->push_back({key, "contains a non-finite number"});
}

void CheckIntrinsics(const Eigen::Matrix3d& K, const std::string& key,
                     std::vector<Problem>* problems) {
  if (!K.allFinite()) {
    problems->push_back({key, "contains a non-finite number"});
    return;
  }
  const double scale = std::max(1.0, K.cwiseAbs().maxCoeff());
  const double tolerance = 1e-12 * scale;
  if (std::abs(K(1, 0)) > tolerance || std::abs(K(2, 0)) > tolerance ||
      std::abs(K(2, 1)) > tolerance) {
    problems->push_back({key, "not upper triangular: K[1,0] = " + FormatDouble(K(1, 0)) +
                                  ", K[2,0] = " + FormatDouble(K(2, 0)) +
                                  ", K[2,1] = " + FormatDouble(K(2, 1)) + " must be 0"});
  }
  if (std::abs(K(2, 2) - 1.0) > 1e-12) {
    problems->push_back({key, "K[2,2] must be 1, found " + FormatDouble(K(2, 2))});
  }
  if (!(K(0, 0) > 0.0)) {
    problems->push_back(
        {key, "focal length fx = K[0,0] = " + FormatDouble(K(0, 0)) + " must be positive"});
  }
  if (!(K(1, 1) > 0.0)) {
    problems->push_back(
        {key, "focal length fy = K[1,1] = " + FormatDouble(K(1, 1)) + " must be positive"});
  }
}

void CheckRotation(const Eigen::Matrix3d& R, const std::string& key,
                   std::vector<Problem>* problems) {
  if (!R.allFinite()) {
    problems->push_back({key, "contains a non-finite number"});
    return;
  }
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > kRotationTolerance) {
    problems->push_back({key, "not a rotation: max |R^T R - I| = " + FormatDouble(error) +
                                  " exceeds " + FormatDouble(kRotationTolerance)});
  } else if (R.determinant() < 0.0) {
    problems->push_back({key, "a reflection (det R = -1), not a rotation"});
  }
}

void CheckFundamental(const StereoRig& rig, const std::string& key,
                      std::vector<Problem>* problems) {
  if (!rig.F.allFinite()) {
    problems->push_back({key, "contains a non-finite number"});
    return;
  }
  if (rig.F.isZero(0.0)) {
    problems->push_back({key, "is zero: expected a rank-2 fundamental matrix"});
    return;
  }
  // In pixels the entries of F span many orders of magnitude; judge the rank
  // in image-size units.
  const double left_scale = std::max(1, std::max(rig.left.width, rig.left.height));
  const double right_scale = std::max(1, std::max(rig.right.width, rig.right.height));
  const Eigen::Matrix3d scaled = Eigen::Vector3d(right_scale, right_scale, 1.0).asDiagonal() *
                                 rig.F * Eigen::Vector3d(left_scale, left_scale, 1.0).asDiagonal();
  const Eigen::Vector3d singular = Eigen::JacobiSVD<Eigen::Matrix3d>(scaled).singularValues();
  if (singular[2] > kRankTolerance * singular[0]) {
    problems->push_back({key, "has rank 3 (relative singular values 1, " +
                                  FormatDouble(singular[1] / singular[0]) + ", " +
                                  FormatDouble(singular[2] / singular[0]) +
                                  "): a fundamental matrix has rank 2"});
  } else if (singular[1] <= kRankTolerance * singular[0]) {
    problems->push_back({key, "has rank 1: a fundamental matrix has rank 2"});
  }
}

std::vector<Problem> FindProblems(const StereoRig& rig, const RigKeys& keys) {
  std::vector<Problem> problems;
  if (rig.units.empty()) problems.push_back({keys.units, "must not be empty"});
  for (int i = 0; i < 2; ++i) {
    const Camera& camera = rig.camera(i);
    if (camera.width <= 0) {
      problems.push_back(
          {keys.width[i], "image width must be positive, found " + std::to_string(camera.width)});
    }
    if (camera.height <= 0) {
      problems.push_back({keys.height[i],
                          "image height must be positive, found " + std::to_string(camera.height)});
    }
    if (rig.weak) continue;
    CheckIntrinsics(camera.K, keys.K[i], &problems);
    CheckFinite(camera.dist, keys.dist[i], &problems);
    CheckRotation(camera.R, keys.R[i], &problems);
    CheckFinite(camera.t, keys.t[i], &problems);
  }
  if (rig.weak) {
    CheckFundamental(rig, keys.F, &problems);
  } else if (rig.left.R.allFinite() && rig.left.t.allFinite() && rig.right.R.allFinite() &&
             rig.right.t.allFinite()) {
    const Eigen::Vector3d left_center = rig.left.Center();
    const Eigen::Vector3d right_center = rig.right.Center();
    const double scale = std::max({1.0, left_center.norm(), right_center.norm()});
    if ((right_center - left_center).norm() <= 1e-9 * scale) {
      problems.push_back({keys.baseline, "zero baseline: both cameras have their centre at " +
                                             VectorText(left_center)});
    }
  }
  return problems;
}

// Throws the first problem located at its key, with the others in the text.
void ThrowIfInvalid(const std::string& path, const StereoRig& rig, const RigKeys& keys) {
  const std::vector<Problem> problems = FindProblems(rig, keys);
  if (problems.empty()) return;
  std::string message = problems.front().message;
  if (problems.size() > 1) {
    message += " (and " + std::to_string(problems.size() - 1) + " more:";
    for (size_t i = 1; i < problems.size(); ++i) {
      message += " " + problems[i].key + ": " + problems[i].message + ";";
    }
    message.back() = ')';
  }
  throw Error(ErrorCode::kValidation, message, ErrorLocation{path, 0, problems.front().key});
}

std::string Lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Runs a reader; errors without a file get `path`, OpenCV errors become Error.
template <typename Function>
auto WithFileErrors(const std::string& path, Function function) -> decltype(function()) {
  try {
    return function();
  } catch (const Error& e) {
    if (!e.location().file.empty()) throw;
    throw Error(e.code(), e.message(), ErrorLocation{path, e.location().line, e.location().key});
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::kParse, "cannot use the calibration: " + e.err,
                ErrorLocation{path, 0, ""});
  }
}

std::string KeysOf(const StorageNode& map) {
  std::string keys;
  for (const std::string& key : map.keys()) keys += (keys.empty() ? "" : ", ") + key;
  return keys.empty() ? "none" : keys;
}

// Image sizes of both cameras: image_width/image_height (both cameras),
// image_width1/image_height1 and image_width2/image_height2 (per camera), or
// OpenCV's cv::Size as imageSize / image_size ([width, height]).
void ReadImageSizes(const StorageNode& root, StereoRig* rig, RigKeys* keys) {
  for (int i = 0; i < 2; ++i) {
    const std::string suffix = std::to_string(i + 1);
    Camera& camera = rig->camera(i);
    if (HasKey(root, "image_width" + suffix) || HasKey(root, "image_height" + suffix)) {
      keys->width[i] = "image_width" + suffix;
      keys->height[i] = "image_height" + suffix;
      camera.width = ReadIntKey(root, keys->width[i]);
      camera.height = ReadIntKey(root, keys->height[i]);
    } else if (HasKey(root, "image_width") || HasKey(root, "image_height")) {
      keys->width[i] = "image_width";
      keys->height[i] = "image_height";
      camera.width = ReadIntKey(root, "image_width");
      camera.height = ReadIntKey(root, "image_height");
    } else if (HasKey(root, "imageSize") || HasKey(root, "image_size")) {
      const std::string key = HasKey(root, "imageSize") ? "imageSize" : "image_size";
      keys->width[i] = keys->height[i] = key;
      const Eigen::MatrixXd size = ReadMatrixKey(root, key, 1, 2);
      camera.width = static_cast<int>(size(0, 0));
      camera.height = static_cast<int>(size(0, 1));
      if (size(0, 0) != camera.width || size(0, 1) != camera.height) {
        throw Error(ErrorCode::kParse, "expected integer [width, height]",
                    ErrorLocation{"", 0, key});
      }
    } else {
      throw Error(ErrorCode::kValidation,
                  "missing key: the image size is needed; add image_width and image_height "
                  "(or image_width1/image_height1 and image_width2/image_height2)",
                  ErrorLocation{"", 0, "image_width"});
    }
  }
}

StereoRig ReadNative(const std::string& path, const StorageNode& root) {
  StereoRig rig;
  WithFileErrors(path, [&] { read(root, rig, StereoRig()); });
  ThrowIfInvalid(path, rig, NativeKeys());
  return rig;
}

}  // namespace

std::vector<std::string> ValidateRig(const StereoRig& rig) {
  std::vector<std::string> messages;
  for (const Problem& problem : FindProblems(rig, NativeKeys())) {
    messages.push_back(problem.key + ": " + problem.message);
  }
  return messages;
}

void WriteRig(const std::string& path, const StereoRig& rig) {
  const std::vector<std::string> problems = ValidateRig(rig);
  if (!problems.empty()) {
    throw Error(ErrorCode::kInvalidArgument, "refusing to write an invalid rig: " + problems[0],
                ErrorLocation{path, 0, ""});
  }
  // The format follows the extension, as cv::FileStorage does; YAML otherwise.
  const std::string lower = Lowercase(path);
  const int format = EndsWith(lower, ".xml")    ? cv::FileStorage::FORMAT_XML
                     : EndsWith(lower, ".json") ? cv::FileStorage::FORMAT_JSON
                                                : cv::FileStorage::FORMAT_YAML;
  std::string text;
  try {
    cv::FileStorage storage("rig", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | format);
    write(storage, std::string(), rig);
    text = storage.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::kIo, "cannot format the rig: " + e.err, ErrorLocation{path, 0, ""});
  }
  WriteFileAtomically(path, [&](std::ostream& out) { out << text; });
}

StereoRig ReadRig(const std::string& path) {
  if (EndsWith(Lowercase(path), ".csv")) {
    throw Error(ErrorCode::kInvalidArgument,
                "DLT coefficients (.csv) carry no image size: import them with the image width "
                "and height (ImportDltCoefficients)",
                ErrorLocation{path, 0, ""});
  }
  const StorageNode root = ReadStorageFile(path);
  if (HasKey(root, "cameras")) return ReadNative(path, root);
  if (HasKey(root, "M1")) return ImportOpenCvStereo(path);
  if (HasKey(root, "P1")) return ImportProjectionMatrices(path);
  if (HasKey(root, "F")) return ImportWeakCalibration(path);
  throw Error(ErrorCode::kValidation,
              "unrecognized calibration: expected the key cameras (rig.yml), M1 D1 M2 D2 R T "
              "(OpenCV stereo), P1 P2 (projection matrices) or F (weak calibration); found keys: " +
                  KeysOf(root),
              ErrorLocation{path, 0, ""});
}

StereoRig ImportOpenCvStereo(const std::string& path, const std::string& extrinsics_path) {
  const StorageNode primary_root = ReadStorageFile(path);
  const StorageNode secondary_root =
      extrinsics_path.empty() ? StorageNode() : ReadStorageFile(extrinsics_path);

  // Each key comes from the first file that has it; errors name that file.
  auto in_secondary = [&](const std::string& key) {
    return !HasKey(primary_root, key) && !extrinsics_path.empty() && HasKey(secondary_root, key);
  };
  auto file_of = [&](const std::string& key) { return in_secondary(key) ? extrinsics_path : path; };
  auto root_of = [&](const std::string& key) -> const StorageNode& {
    return in_secondary(key) ? secondary_root : primary_root;
  };
  auto read_key = [&](const std::string& key, const auto& reader) {
    if (!HasKey(root_of(key), key)) {
      const std::string where =
          extrinsics_path.empty() ? "" : " (looked in " + path + " and " + extrinsics_path + ")";
      throw Error(ErrorCode::kValidation,
                  "missing key: OpenCV stereo calibration needs M1 D1 M2 D2 R T" + where,
                  ErrorLocation{path, 0, key});
    }
    return WithFileErrors(file_of(key), [&] { return reader(root_of(key), key); });
  };
  auto matrix_reader = [](int rows, int cols) {
    return [rows, cols](const StorageNode& root, const std::string& key) {
      return Eigen::MatrixXd(ReadMatrixKey(root, key, rows, cols));
    };
  };
  auto distortion_reader = [](const StorageNode& root, const std::string& key) {
    return ReadDistortionKey(root, key);
  };
  // R may be a 3x3 matrix or a Rodrigues vector, as cv::stereoCalibrate users store both.
  auto rotation_reader = [](const StorageNode& root, const std::string& key) {
    const StorageNode& node = root[key];
    const bool is_vector =
        (node.IsMap() && node["rows"].IsInt() && node["cols"].IsInt() &&
         ((node["rows"].AsInt() == 3 && node["cols"].AsInt() == 1) ||
          (node["rows"].AsInt() == 1 && node["cols"].AsInt() == 3))) ||
        (node.IsSeq() && node.size() == 3);
    if (!is_vector) return Eigen::MatrixXd(ReadMatrixKey(root, key, 3, 3));
    const Eigen::MatrixXd rodrigues = ReadMatrixKey(root, key, 3, 1);
    cv::Mat rotation;
    cv::Rodrigues(cv::Mat(cv::Vec3d(rodrigues(0), rodrigues(1), rodrigues(2))), rotation);
    Eigen::MatrixXd matrix(3, 3);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) matrix(r, c) = rotation.at<double>(r, c);
    }
    return matrix;
  };

  StereoRig rig;
  RigKeys keys = NativeKeys();
  rig.left.name = "left";
  rig.right.name = "right";
  rig.left.K = read_key("M1", matrix_reader(3, 3));
  rig.left.dist = read_key("D1", distortion_reader);
  rig.right.K = read_key("M2", matrix_reader(3, 3));
  rig.right.dist = read_key("D2", distortion_reader);
  rig.right.R = read_key("R", rotation_reader);
  rig.right.t = read_key("T", matrix_reader(3, 1));
  keys.K = {"M1", "M2"};
  keys.dist = {"D1", "D2"};
  keys.R = {"R", "R"};
  keys.t = {"T", "T"};
  keys.baseline = "T";
  const bool sizes_in_secondary =
      !extrinsics_path.empty() && !HasKey(primary_root, "image_width") &&
      !HasKey(primary_root, "image_width1") && !HasKey(primary_root, "imageSize") &&
      !HasKey(primary_root, "image_size");
  WithFileErrors(sizes_in_secondary ? extrinsics_path : path, [&] {
    ReadImageSizes(sizes_in_secondary ? secondary_root : primary_root, &rig, &keys);
  });
  ThrowIfInvalid(path, rig, keys);
  rig.UpdateFundamental();
  return rig;
}

StereoRig ImportProjectionMatrices(const std::string& path) {
  const StorageNode root = ReadStorageFile(path);
  StereoRig rig;
  RigKeys keys = NativeKeys();
  WithFileErrors(path, [&] {
    for (int i = 0; i < 2; ++i) {
      const std::string suffix = std::to_string(i + 1);
      const std::string p_key = "P" + suffix;
      const std::string d_key = "D" + suffix;
      Camera& camera = rig.camera(i);
      camera.name = i == 0 ? "left" : "right";
      const Matrix3x4d projection = ReadMatrixKey(root, p_key, 3, 4);
      if (!DecomposeProjectionMatrix(projection, &camera.K, &camera.R, &camera.t)) {
        throw Error(ErrorCode::kValidation,
                    "the left 3x3 block is singular: not the projection matrix of a camera",
                    ErrorLocation{"", 0, p_key});
      }
      if (HasKey(root, d_key)) camera.dist = ReadDistortionKey(root, d_key);
      keys.K[i] = keys.R[i] = keys.t[i] = p_key;
      keys.dist[i] = d_key;
    }
    keys.baseline = "P1";
    ReadImageSizes(root, &rig, &keys);
  });
  ThrowIfInvalid(path, rig, keys);
  rig.UpdateFundamental();
  return rig;
}

StereoRig ImportWeakCalibration(const std::string& path) {
  const StorageNode root = ReadStorageFile(path);
  StereoRig rig;
  rig.weak = true;
  rig.left.name = "left";
  rig.right.name = "right";
  RigKeys keys = NativeKeys();
  WithFileErrors(path, [&] {
    rig.F = ReadMatrixKey(root, "F", 3, 3);
    ReadImageSizes(root, &rig, &keys);
  });
  ThrowIfInvalid(path, rig, keys);
  rig.F /= rig.F.norm();
  return rig;
}

StereoRig ImportDltCoefficients(const std::string& csv_path, int width, int height) {
  return WithFileErrors(csv_path, [&] {
    CsvReader csv(csv_path);
    const std::vector<std::string>& header = csv.header();
    if (header.size() < 2) {
      csv.Fail(
          "expected one column of 11 DLT coefficients per camera (at least 2 columns), "
          "found " +
          std::to_string(header.size()));
    }
    // easyWand and Argus write no header; a first row of numbers is data.
    std::vector<std::array<double, 2>> rows;
    int numeric_fields = 0;
    std::array<double, 2> first_row{};
    for (size_t c = 0; c < header.size(); ++c) {
      double value = 0.0;
      if (ParseDouble(header[c], &value) && std::isfinite(value)) {
        ++numeric_fields;
        if (c < 2) first_row[c] = value;
      }
    }
    const bool header_is_data = numeric_fields == static_cast<int>(header.size());
    if (numeric_fields != 0 && !header_is_data) {
      throw Error(ErrorCode::kParse,
                  "the first row mixes numbers and text: expected camera names or coefficients",
                  ErrorLocation{"", 1, ""});
    }
    if (header_is_data) rows.push_back(first_row);
    while (csv.Next()) {
      if (static_cast<int>(rows.size()) == kDltCoefficients) {
        csv.Fail("more than 11 coefficient rows: expected exactly 11 DLT coefficients per camera");
      }
      if (csv.field_count() != static_cast<int>(header.size())) {
        csv.Fail("expected " + std::to_string(header.size()) + " fields, found " +
                 std::to_string(csv.field_count()));
      }
      rows.push_back({csv.GetDouble(0), csv.GetDouble(1)});
    }
    if (static_cast<int>(rows.size()) != kDltCoefficients) {
      csv.Fail("found " + std::to_string(rows.size()) +
               " coefficient rows: expected exactly 11 DLT coefficients per camera");
    }

    StereoRig rig;
    RigKeys keys = NativeKeys();
    for (int i = 0; i < 2; ++i) {
      const std::string column = header_is_data ? "column " + std::to_string(i + 1) : header[i];
      Matrix3x4d dlt;
      dlt << rows[0][i], rows[1][i], rows[2][i], rows[3][i], rows[4][i], rows[5][i], rows[6][i],
          rows[7][i], rows[8][i], rows[9][i], rows[10][i], 1.0;
      // DLT y grows upwards from the bottom edge: y_top = height - y_dlt
      // (docs/calibration-formats.md explains the choice).
      Eigen::Matrix3d flip;
      flip << 1.0, 0.0, 0.0, 0.0, -1.0, static_cast<double>(height), 0.0, 0.0, 1.0;
      Camera& camera = rig.camera(i);
      camera.name = i == 0 ? "left" : "right";
      camera.width = width;
      camera.height = height;
      if (!DecomposeProjectionMatrix(flip * dlt, &camera.K, &camera.R, &camera.t)) {
        throw Error(ErrorCode::kValidation,
                    "the coefficients L1-L3, L5-L7, L9-L11 are singular: not a camera",
                    ErrorLocation{"", 0, column});
      }
      keys.K[i] = keys.R[i] = keys.t[i] = column;
      keys.width[i] = "width";
      keys.height[i] = "height";
    }
    keys.baseline = "columns 1 and 2";
    ThrowIfInvalid(csv_path, rig, keys);
    rig.UpdateFundamental();
    return rig;
  });
}

}  // namespace swarmtrack
