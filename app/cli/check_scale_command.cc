#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/calibration/stereo_calibration.h"
#include "core/io/csv.h"

#include <array>
#include <iostream>

namespace swarmtrack::cli {
namespace {

// Columns of the points file: one row per observation of the two points.
constexpr std::array<const char*, 8> kColumns = {"left_ax", "left_ay", "right_ax", "right_ay",
                                                 "left_bx", "left_by", "right_bx", "right_by"};

std::vector<ScaleObservation> ReadScaleObservations(const std::string& path) {
  CsvReader csv(path);
  std::array<int, 8> column{};
  for (size_t i = 0; i < kColumns.size(); ++i) column[i] = csv.RequireColumn(kColumns[i]);
  std::vector<ScaleObservation> observations;
  while (csv.Next()) {
    std::array<double, 8> v{};
    for (size_t i = 0; i < kColumns.size(); ++i) v[i] = csv.GetDouble(column[i]);
    observations.push_back({{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]}});
  }
  if (observations.empty()) {
    throw Error(ErrorCode::kValidation, "no observations: expected one row per pair of points",
                {path, 0, ""});
  }
  return observations;
}

}  // namespace

int RunCheckScaleCommand(int argc, char** argv) {
  std::string rig_path, points_path;
  double length = 0;
  ArgParser args("check-scale",
                 "Check a calibration's scale: triangulate two points a known distance apart "
                 "(two clicked points, or a wand's ends in many frames) and report the error.");
  args.Required("--rig", &rig_path, "FILE", "rig file");
  args.Required("--points", &points_path, "CSV",
                "pixels of both points in both views, columns left_ax,left_ay,right_ax,"
                "right_ay,left_bx,left_by,right_bx,right_by");
  args.Add("--length", &length, "LENGTH", "true distance between the points, in the rig's units");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;
  if (!(length > 0)) {
    std::cerr << "swarmtrack check-scale: --length must be a positive distance\n";
    return kExitUsage;
  }
  const StereoRig rig = ReadRig(rig_path);
  const ScaleReport report = CheckScale(rig, ReadScaleObservations(points_path), length);
  std::cout << report.ToText(rig.units);
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
