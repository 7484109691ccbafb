#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/project_args.h"
#include "app/version.h"
#include "core/calibration/rig_io.h"
#include "core/project/options_json.h"
#include "core/tracks/track_export.h"

#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarmtrack::cli {

int RunExportCommand(int argc, char** argv) {
  // With --project, the project's tracks, rig and parameters.
  const std::optional<ProjectArg> project = ReadProjectArg(argc, argv);
  std::string project_path;
  std::string tracks_path;
  std::string from = "csv";
  std::string format;
  std::optional<std::string> rig_path;
  std::string selection_text = "all";
  std::string out_path;
  ArgParser args("export",
                 "Convert tracks to the tracks CSV, DLTdv8 xypts/xyzpts CSV or JSON with metadata, "
                 "optionally only some of them.");
  args.Add("--project", &project_path, "FILE",
           "a .swarmproj: its tracks, calibration and parameters (the flags below override "
           "them)");
  args.Add("--tracks", &tracks_path, "FILE", "tracks to export (required without --project)");
  args.AddChoice("--from", &from, {"csv", "xypts", "xyzpts", "json"},
                 "format of --tracks (xypts needs --rig)");
  args.AddChoice("--format", &format, {"csv", "xypts", "xyzpts", "json"}, "output format");
  args.Add("--rig", &rig_path, "FILE",
           "calibration: needed for xypts (image heights), stored in json, used to triangulate "
           "or project imported DLTdv points");
  args.Add("--selection", &selection_text, "WHICH",
           "all, verified (verified points only) or ids:1,2,3");
  args.Required("--out", &out_path, "FILE",
                "output file (written atomically); for xypts and xyzpts the prefix of DLTdv8's "
                "files: --out run1 (or run1_xypts.csv) writes run1_xypts.csv, run1_xyzpts.csv, "
                "run1_xyzres.csv, run1_offsets.csv and run1_track_ids.csv (xyzpts: "
                "run1_xyzpts.csv and run1_track_ids.csv)");
  args.SetEpilog(
      "DLTdv files: one row per frame from frame 0, NaN where missing, y counted up from the "
      "bottom edge (y_dlt = image_height - y), as in docs/calibration-formats.md.");
  if (project) {
    tracks_path = ProjectTracksPath(*project);
    if (!project->project.rig.empty()) rig_path = project->project.rig;
  }
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;
  if (tracks_path.empty()) {
    std::cerr << "swarmtrack export: --tracks is required (or give --project)\n";
    return kExitUsage;
  }
  if (format.empty()) {
    std::cerr << "swarmtrack export: --format is required (csv, xypts, xyzpts or json)\n";
    return kExitUsage;
  }
  const TrackSelection selection = TrackSelection::Parse(selection_text);
  const TracksFormat output = ParseTracksFormat(format);
  if (output == TracksFormat::kXypts && !rig_path) {
    std::cerr << "swarmtrack export: --format xypts needs --rig (the image heights flip y)\n";
    return kExitUsage;
  }
  TracksMetadata metadata;
  metadata.software_version = kSwarmTrackVersion;
  if (rig_path) {
    metadata.rig = ReadRig(*rig_path);
    metadata.units = metadata.rig->units;
  }
  if (project) {
    metadata.parameters =
        RunParametersJson(project->project.detection, project->project.reconstruction);
  }
  const TracksFormat input = ParseTracksFormat(from);
  TrackSet tracks;
  if (input == TracksFormat::kJson) {
    // Keep what the JSON knows (parameters, rig, units) unless the command line says otherwise.
    TracksJson json = ReadTracksJson(tracks_path);
    tracks = std::move(json.tracks);
    metadata.parameters = json.metadata.parameters;
    if (!rig_path) {
      metadata.rig = json.metadata.rig;
      metadata.units = json.metadata.units;
    }
  } else {
    tracks = ImportTracks(tracks_path, input, metadata.rig ? &*metadata.rig : nullptr);
  }
  const std::vector<std::string> files =
      ExportTracks(out_path, output, tracks, selection, metadata);
  const TrackSet written = SelectTracks(tracks, selection);
  std::cout << "wrote " << written.size() << " tracks (" << written.PointCount() << " points) as "
            << format << " to";
  for (const std::string& file : files) std::cout << " " << file;
  std::cout << "\n";
  return kExitSuccess;
}

}  // namespace swarmtrack::cli
