#include "core/calibration/rig_io.h"

#include "core/base/error.h"
#include "core/calibration/rig_file_storage.h"
#include "core/geometry/epipolar.h"
#include "core/geometry/protocol_rig.h"
#include "core/geometry/test_rigs.h"
#include "core/io/csv.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

namespace swarmtrack {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "swarmtrack_rig_io_test_" + name;
}

std::string BadRig(const std::string& name) {
  return std::string(SWARMTRACK_TEST_DATA_DIR) + "/rigs/bad/" + name;
}

cv::Mat ToMat(const Eigen::MatrixXd& m) {
  cv::Mat mat(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < mat.rows; ++r) {
    for (int c = 0; c < mat.cols; ++c) mat.at<double>(r, c) = m(r, c);
  }
  return mat;
}

std::vector<Eigen::Vector3d> CubePoints(int count) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(unit(rng), unit(rng), unit(rng));
  return points;
}

// The same geometry as `reference` in a world frame that is `reference`'s
// left camera frame: the point `world` is `left_from_world(world)` there.
void ExpectSameProjections(const StereoRig& reference, const StereoRig& imported,
                           bool imported_world_is_left_camera, double tolerance_px) {
  for (const Eigen::Vector3d& world : CubePoints(200)) {
    const Eigen::Vector3d in_imported =
        imported_world_is_left_camera ? reference.left.CamFromWorld(world) : world;
    EXPECT_LT((imported.left.Project(in_imported) - reference.left.Project(world)).norm(),
              tolerance_px);
    EXPECT_LT((imported.right.Project(in_imported) - reference.right.Project(world)).norm(),
              tolerance_px);
    EXPECT_TRUE(imported.left.IsInFront(in_imported));
    EXPECT_TRUE(imported.right.IsInFront(in_imported));
  }
}

void ExpectCamerasEqual(const Camera& a, const Camera& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.K, b.K);
  EXPECT_EQ(a.dist, b.dist);
  EXPECT_EQ(a.R, b.R);
  EXPECT_EQ(a.t, b.t);
}

// Runs `load` and returns the Error it throws; fails the test when none is thrown.
template <typename Load>
Error ExpectError(Load load) {
  try {
    load();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected a swarmtrack::Error";
  return Error(ErrorCode::kInternal, "no error");
}

TEST(RigIo, WriteThenReadGivesTheSameRig) {
  StereoRig rig = MakeDistortedProtocolRig();
  rig.left.name = "cam A";
  rig.units = "mm";
  const std::pair<const char*, char> formats[] = {
      {"rig.yml", '%'}, {"rig.xml", '<'}, {"rig.json", '{'}};
  for (const auto& [name, first_char] : formats) {
    const std::string path = TempPath(name);
    WriteRig(path, rig);
    const StereoRig back = ReadRig(path);
    ExpectCamerasEqual(back.left, rig.left);
    ExpectCamerasEqual(back.right, rig.right);
    EXPECT_EQ(back.units, "mm");
    EXPECT_FALSE(back.weak);
    EXPECT_LT((back.F - rig.F).norm(), 1e-15);
    // No temporary file is left behind, and the file is plain FileStorage.
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      EXPECT_EQ(entry.path().string().find(path + "."), std::string::npos) << entry.path();
    }
    std::ifstream raw(path);
    EXPECT_EQ(raw.get(), first_char);
    cv::FileStorage fs(path, cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    EXPECT_EQ(static_cast<int>(fs["version"]), 1);
    EXPECT_EQ(fs["cameras"].size(), 2u);
    cv::Mat K;
    fs["cameras"][1]["K"] >> K;
    EXPECT_EQ(K.at<double>(0, 0), rig.right.K(0, 0));
  }
}

TEST(RigIo, FileStorageIdiomForCameras) {
  const Camera camera = MakeDistortedProtocolRig().right;
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  out << "camera" << camera;
  const std::string text = out.releaseAndGetString();
  // Written by cv::FileStorage, read back by our own parsers.
  const StorageNode in = ParseStorageText(text, "camera.yml");
  Camera back;
  read(in["camera"], back, Camera());
  ExpectCamerasEqual(back, camera);
  Camera missing;
  missing.name = "unchanged";
  Camera default_camera;
  default_camera.name = "default";
  read(in["no_such_camera"], missing, default_camera);  // a missing node gives the default
  EXPECT_EQ(missing.name, "default");
}

TEST(RigIo, WeakRigRoundTrip) {
  StereoRig rig = MakeProtocolRig();
  StereoRig weak;
  weak.weak = true;
  weak.F = rig.F;
  weak.left.name = "left";
  weak.right.name = "right";
  weak.left.width = weak.right.width = 800;
  weak.left.height = weak.right.height = 600;
  const std::string path = TempPath("weak.yml");
  WriteRig(path, weak);
  const StereoRig back = ReadRig(path);
  EXPECT_TRUE(back.weak);
  EXPECT_FALSE(back.HasMetric());
  EXPECT_EQ(back.F, weak.F);
  EXPECT_EQ(back.right.height, 600);
}

TEST(RigIo, WriteRefusesInvalidRigAndKeepsTheOldFile) {
  const std::string path = TempPath("keep.yml");
  WriteRig(path, MakeProtocolRig());
  StereoRig bad = MakeProtocolRig();
  bad.right = bad.left;
  const Error e = ExpectError([&] { WriteRig(path, bad); });
  EXPECT_NE(std::string(e.what()).find("zero baseline"), std::string::npos) << e.what();
  EXPECT_EQ(ReadRig(path).right.name, "right");
}

void WriteOpenCvIntrinsics(cv::FileStorage& fs, const StereoRig& rig) {
  fs << "M1" << ToMat(rig.left.K) << "D1" << ToMat(rig.left.dist.transpose()) << "M2"
     << ToMat(rig.right.K) << "D2" << ToMat(rig.right.dist.transpose());
}

void WriteOpenCvExtrinsics(cv::FileStorage& fs, const StereoRig& rig) {
  fs << "R" << ToMat(rig.RelativeRotation()) << "T" << ToMat(rig.RelativeTranslation());
}

TEST(RigIo, ImportsOpenCvStereoCalibration) {
  const StereoRig rig = MakeDistortedProtocolRig();
  const std::string path = TempPath("stereo.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "image_width" << 800 << "image_height" << 800;
    WriteOpenCvIntrinsics(fs, rig);
    WriteOpenCvExtrinsics(fs, rig);
    fs << "E" << ToMat(rig.Essential());
  }
  for (const StereoRig& imported : {ReadRig(path), ImportOpenCvStereo(path)}) {
    EXPECT_EQ(imported.left.R, Eigen::Matrix3d::Identity());
    EXPECT_EQ(imported.left.t, Eigen::Vector3d::Zero());
    EXPECT_EQ(imported.right.K, rig.right.K);
    EXPECT_EQ(imported.right.dist, rig.right.dist);
    EXPECT_NEAR(imported.Baseline(), rig.Baseline(), 1e-12);
    ExpectSameProjections(rig, imported, /*imported_world_is_left_camera=*/true, 1e-9);
    EXPECT_LT((imported.F - rig.F).norm(), 1e-9);
  }
}

TEST(RigIo, ImportsOpenCvStereoSplitOverTwoFiles) {
  const StereoRig rig = MakeDistortedProtocolRig();
  const std::string intrinsics = TempPath("intrinsics.yml");
  const std::string extrinsics = TempPath("extrinsics.xml");
  {
    cv::FileStorage fs(intrinsics, cv::FileStorage::WRITE);
    WriteOpenCvIntrinsics(fs, rig);
    fs << "imageSize" << cv::Size(800, 800);  // as cv::Size, [w, h]
  }
  {
    cv::FileStorage fs(extrinsics, cv::FileStorage::WRITE);
    // Rotation as a Rodrigues vector, as many stereoCalibrate users store it.
    cv::Mat rvec;
    cv::Rodrigues(ToMat(rig.RelativeRotation()), rvec);
    fs << "R" << rvec << "T" << ToMat(rig.RelativeTranslation().transpose());
  }
  const StereoRig imported = ImportOpenCvStereo(intrinsics, extrinsics);
  EXPECT_EQ(imported.left.width, 800);
  ExpectSameProjections(rig, imported, true, 1e-9);
  // The intrinsics alone are not a rig: the message names the missing key.
  const Error e = ExpectError([&] { ReadRig(intrinsics); });
  EXPECT_EQ(e.location().key, "R");
  EXPECT_EQ(e.location().file, intrinsics);
  EXPECT_NE(e.message().find("missing key"), std::string::npos) << e.what();
}

TEST(RigIo, ImportsProjectionMatricesAndRoundTrips) {
  const StereoRig rig = MakeDistortedProtocolRig();
  const std::string path = TempPath("projections.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "P1" << ToMat(-2.5 * rig.left.ProjectionMatrix()) << "P2"
       << ToMat(1e-3 * rig.right.ProjectionMatrix()) << "D1" << ToMat(rig.left.dist.transpose())
       << "D2" << ToMat(rig.right.dist) << "image_width" << 800 << "image_height" << 800;
  }
  const StereoRig imported = ReadRig(path);
  EXPECT_LT((imported.left.K - rig.left.K).norm(), 1e-9);
  EXPECT_LT((imported.right.R - rig.right.R).norm(), 1e-12);
  EXPECT_LT((imported.right.t - rig.right.t).norm(), 1e-12);
  ExpectSameProjections(rig, imported, false, 1e-9);
  const std::string native = TempPath("projections_native.yml");
  WriteRig(native, imported);
  const StereoRig back = ReadRig(native);
  ExpectCamerasEqual(back.left, imported.left);
  ExpectCamerasEqual(back.right, imported.right);
}

// DLT coefficients of a camera whose image has its origin at the bottom left.
std::array<double, 11> DltCoefficients(const Camera& camera) {
  Eigen::Matrix3d flip;
  flip << 1, 0, 0, 0, -1, camera.height, 0, 0, 1;
  Matrix3x4d dlt = flip * camera.ProjectionMatrix();
  dlt /= dlt(2, 3);
  return {dlt(0, 0), dlt(0, 1), dlt(0, 2), dlt(0, 3), dlt(1, 0), dlt(1, 1),
          dlt(1, 2), dlt(1, 3), dlt(2, 0), dlt(2, 1), dlt(2, 2)};
}

void WriteDltCsv(const std::string& path, const StereoRig& rig, bool header, int rows = 11) {
  std::ofstream out(path);
  CsvWriter csv(out);
  if (header) csv.Field("cam1").Field("cam2").Field("cam3").EndRow();
  const std::array<double, 11> left = DltCoefficients(rig.left);
  const std::array<double, 11> right = DltCoefficients(rig.right);
  for (int i = 0; i < rows; ++i) {
    csv.Field(left[i % 11]).Field(right[i % 11]).Field(0.5).EndRow();  // a 3rd camera is ignored
  }
}

TEST(RigIo, DltImportReproducesKnownProjections) {
  const StereoRig rig = MakeProtocolRig();
  const std::array<double, 11> L = DltCoefficients(rig.left);
  for (bool header : {false, true}) {
    const std::string path = TempPath(header ? "dlt_header.csv" : "dlt.csv");
    WriteDltCsv(path, rig, header);
    const StereoRig imported = ImportDltCoefficients(path, 800, 800);
    ASSERT_TRUE(imported.HasMetric());
    for (const Eigen::Vector3d& X : CubePoints(100)) {
      // The DLT equations, in DLT image coordinates (origin bottom left).
      const double w = L[8] * X.x() + L[9] * X.y() + L[10] * X.z() + 1.0;
      const double u = (L[0] * X.x() + L[1] * X.y() + L[2] * X.z() + L[3]) / w;
      const double v = (L[4] * X.x() + L[5] * X.y() + L[6] * X.z() + L[7]) / w;
      const Eigen::Vector2d pixel = imported.left.Project(X);
      EXPECT_NEAR(pixel.x(), u, 1e-9);
      EXPECT_NEAR(pixel.y(), 800.0 - v, 1e-9);  // y_top = height - y_dlt
      EXPECT_LT((pixel - rig.left.Project(X)).norm(), 1e-9);
      EXPECT_LT((imported.right.Project(X) - rig.right.Project(X)).norm(), 1e-9);
      EXPECT_TRUE(imported.left.IsInFront(X));
      EXPECT_TRUE(imported.right.IsInFront(X));
    }
    EXPECT_LT((imported.left.K - rig.left.K).norm(), 1e-8);
    EXPECT_THROW(ReadRig(path), Error);  // no image size in a DLT file
  }
}

TEST(RigIo, DltImportRejectsBadTables) {
  const StereoRig rig = MakeProtocolRig();
  const std::string short_path = TempPath("dlt_short.csv");
  WriteDltCsv(short_path, rig, false, 10);
  Error e = ExpectError([&] { ImportDltCoefficients(short_path, 800, 800); });
  EXPECT_NE(e.message().find("found 10 coefficient rows"), std::string::npos) << e.what();
  EXPECT_EQ(e.location().file, short_path);

  const std::string long_path = TempPath("dlt_long.csv");
  WriteDltCsv(long_path, rig, true, 12);
  e = ExpectError([&] { ImportDltCoefficients(long_path, 800, 800); });
  EXPECT_NE(e.message().find("more than 11"), std::string::npos) << e.what();
  EXPECT_EQ(e.location().line, 13);

  const std::string text_path = TempPath("dlt_text.csv");
  {
    std::ofstream out(text_path);
    for (int i = 0; i < 11; ++i) out << (i == 4 ? "1.0,abc\n" : "1.0,2.0\n");
  }
  e = ExpectError([&] { ImportDltCoefficients(text_path, 800, 800); });
  EXPECT_EQ(e.location().line, 5);
  EXPECT_NE(e.message().find("expected a finite number"), std::string::npos) << e.what();

  const std::string one_column = TempPath("dlt_one_column.csv");
  {
    std::ofstream out(one_column);
    for (int i = 0; i < 11; ++i) out << i + 1 << "\n";
  }
  e = ExpectError([&] { ImportDltCoefficients(one_column, 800, 800); });
  EXPECT_NE(e.message().find("at least 2 columns"), std::string::npos) << e.what();

  WriteDltCsv(short_path, rig, false);
  e = ExpectError([&] { ImportDltCoefficients(short_path, 0, 800); });
  EXPECT_EQ(e.location().key, "width");
  EXPECT_NE(e.message().find("must be positive"), std::string::npos) << e.what();
}

TEST(RigIo, ImportsWeakCalibration) {
  const StereoRig rig = MakeProtocolRig();
  const std::string shared = TempPath("weak_shared.yml");
  const std::string per_camera = TempPath("weak_per_camera.yml");
  {
    cv::FileStorage fs(shared, cv::FileStorage::WRITE);
    fs << "F" << ToMat(-42.0 * rig.F) << "image_width" << 800 << "image_height" << 800;
  }
  {
    cv::FileStorage fs(per_camera, cv::FileStorage::WRITE);
    fs << "F" << ToMat(rig.F) << "image_width1" << 800 << "image_height1" << 800 << "image_width2"
       << 640 << "image_height2" << 480;
  }
  const StereoRig weak = ReadRig(shared);
  EXPECT_TRUE(weak.weak);
  EXPECT_NEAR(weak.F.norm(), 1.0, 1e-12);
  EXPECT_LT((weak.F + rig.F).norm(), 1e-12);
  const Eigen::Vector3d X(0.3, 0.3, 0.3);
  const Eigen::Vector2d off(1.5, -2.0);
  EXPECT_NEAR(PairingCost(weak, rig.left.Project(X), rig.right.Project(X) + off),
              PairingCost(rig, rig.left.Project(X), rig.right.Project(X) + off), 1e-9);
  const StereoRig sized = ImportWeakCalibration(per_camera);
  EXPECT_EQ(sized.right.width, 640);
  EXPECT_EQ(sized.right.height, 480);
  EXPECT_EQ(sized.left.width, 800);
}

struct BadCase {
  const char* file;
  const char* key;      // expected ErrorLocation::key ("" = no key)
  const char* message;  // expected part of the message
  int line = 0;         // expected line, 0 = not checked
};

TEST(RigIo, BadFilesGetMessagesNamingTheProblem) {
  const BadCase cases[] = {
      {"missing_key.yml", "cameras[1].K", "missing key"},
      {"wrong_size_matrix.yml", "cameras[0].K", "wrong size: expected a 3x3 matrix, found a 2x3"},
      {"nan_number.yml", "cameras[0].t", "non-finite number"},
      {"non_triangular_K.yml", "cameras[0].K", "not upper triangular"},
      {"negative_focal.yml", "cameras[1].K", "fx = K[0,0] = -1600 must be positive"},
      {"non_rotation_R.yml", "cameras[0].R", "not a rotation"},
      {"reflection_R.yml", "cameras[1].R", "reflection"},
      {"rank3_F.yml", "F", "rank 3"},
      {"zero_image_size.yml", "cameras[1].image_width", "must be positive, found 0"},
      {"zero_baseline.yml", "cameras", "zero baseline"},
      {"garbage.yml", "", "syntax error", 3},
      {"truncated.yml", "", "syntax error"},
      {"one_camera.yml", "cameras", "found 1 cameras, expected exactly 2"},
      {"unknown_format.yml", "", "unrecognized calibration"},
      {"future_version.yml", "version", "version 7 is not supported"},
      {"empty.yml", "", "the file is empty"},
      {"not_filestorage.yml", "", "%YAML:1.0"},
      {"string_matrix.yml", "cameras[0].R", "found a string, expected a 3x3 matrix"},
      {"element_count.yml", "cameras[0].K", "has 8 data elements, but rows x cols = 3x3"},
      // A corrupt size must not make OpenCV allocate rows x cols first.
      {"huge_matrix_size.yml", "cameras[0].R",
       "has 9 data elements, but rows x cols = 2000000000x2000000000"},
      {"float_width.yml", "cameras[0].image_width", "found 800.5, expected an integer"},
      {"weak_missing_size.yml", "image_width", "missing key"},
      {"opencv_missing_T.yml", "T", "missing key"},
      {"opencv_rational_distortion.yml", "D2", "only the 5-parameter model"},
      {"projection_singular.yml", "P2", "singular"},
      // Found by rig_fuzzer: OpenCV's YAML parser threw std::length_error here.
      {"empty_key.yml", "", "a key is empty", 7},
      // Found by rig_fuzzer: OpenCV's XML parser dereferences null on these NUL bytes.
      {"nul_bytes.yml", "", "binary data (a NUL byte)", 1},
      // Found by rig_fuzzer: OpenCV's YAML parser looped forever on these two.
      {"top_level_sequence.yml", "", "expected a map of keys at the top level", 4},
      {"indented_top_level.yml", "", "expected a map of keys at the top level", 4},
      // Issue 23: OpenCV 4.6's YAML parser spun forever on these 25 bytes.
      {"opencv_hang.yml", "", "expected a map of keys at the top level, found a string", 2},
  };
  std::set<std::string> covered;
  for (const BadCase& bad : cases) {
    SCOPED_TRACE(bad.file);
    const std::string path = BadRig(bad.file);
    ASSERT_TRUE(std::filesystem::exists(path));
    const Error e = ExpectError([&] { ReadRig(path); });
    EXPECT_EQ(e.location().file, path);
    EXPECT_EQ(e.location().key, bad.key) << e.what();
    EXPECT_NE(e.message().find(bad.message), std::string::npos) << e.what();
    if (bad.line > 0) {
      EXPECT_EQ(e.location().line, bad.line) << e.what();
    }
    covered.insert(bad.file);
  }
  // Every file in the folder is a case here, and none loads.
  for (const auto& entry : std::filesystem::directory_iterator(BadRig(""))) {
    if (entry.path().extension() != ".yml") continue;
    EXPECT_TRUE(covered.count(entry.path().filename().string())) << entry.path();
    EXPECT_THROW(ReadRig(entry.path().string()), Error) << entry.path();
  }
}

// Truncations and byte corruptions of a valid file either load or throw
// Error: never a crash, a hang or another exception type.
TEST(RigIo, CorruptedFilesNeverCrash) {
  const std::string valid = TempPath("valid.yml");
  WriteRig(valid, MakeDistortedProtocolRig());
  std::string text;
  {
    std::ifstream in(valid, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string path = TempPath("corrupted.yml");
  auto try_load = [&](const std::string& content) {
    {
      std::ofstream out(path, std::ios::binary);
      out << content;
    }
    try {
      const StereoRig rig = ReadRig(path);
      EXPECT_TRUE(ValidateRig(rig).empty());
    } catch (const Error&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "non-Error exception " << e.what() << " for:\n" << content;
    }
  };
  int rejected_truncations = 0;
  for (size_t length = 0; length < text.size(); length += 23) {
    try_load(text.substr(0, length));
    try {
      ReadRig(path);
    } catch (const Error&) {
      ++rejected_truncations;
    }
  }
  EXPECT_GT(rejected_truncations, 0);
  std::mt19937 rng(99);
  const std::string replacements = "x-.:[]{}\n \"'!0e%";
  for (int i = 0; i < 300; ++i) {
    std::string corrupted = text;
    corrupted[rng() % corrupted.size()] = replacements[rng() % replacements.size()];
    try_load(corrupted);
  }
}

TEST(RigIo, MissingFileIsFileNotFound) {
  const Error e = ExpectError([] { ReadRig(TempPath("does_not_exist.yml")); });
  EXPECT_EQ(e.code(), ErrorCode::kFileNotFound);
  const Error directory = ExpectError([] { ReadRig(::testing::TempDir()); });
  EXPECT_NE(directory.message().find("is a directory"), std::string::npos) << directory.what();
}

TEST(RigIo, ValidateRigListsEveryProblem) {
  EXPECT_TRUE(ValidateRig(MakeProtocolRig()).empty());
  StereoRig rig = MakeProtocolRig();
  rig.left.K(0, 0) = 0.0;
  rig.right.R *= 2.0;
  rig.right.height = -3;
  const std::vector<std::string> problems = ValidateRig(rig);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].rfind("cameras[0].K: focal length fx", 0), 0u) << problems[0];
  EXPECT_EQ(problems[1].rfind("cameras[1].image_height: ", 0), 0u) << problems[1];
  EXPECT_EQ(problems[2].rfind("cameras[1].R: not a rotation", 0), 0u) << problems[2];
  StereoRig weak;
  weak.weak = true;
  weak.left.width = weak.left.height = weak.right.width = weak.right.height = 10;
  weak.F = Eigen::Matrix3d::Identity();
  ASSERT_EQ(ValidateRig(weak).size(), 1u);
  EXPECT_NE(ValidateRig(weak)[0].find("rank 3"), std::string::npos);
  weak.F.setZero();
  weak.F(0, 1) = 1.0;
  EXPECT_NE(ValidateRig(weak)[0].find("rank 1"), std::string::npos);
}

}  // namespace
}  // namespace swarmtrack
