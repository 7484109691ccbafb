#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_selection.h"
#include "core/tracks/track_set.h"
#include "core/tracks/tracks_json.h"

#include <string>
#include <vector>

namespace swarmtrack {

// The export and import formats, shared by `swarmtrack export` and the GUI.
enum class TracksFormat {
  kCsv,     // tracks CSV of formats.md (tracks_csv.h)
  kXypts,   // DLTdv8 image points (dltdv_io.h); needs the rig's image heights
  kXyzpts,  // DLTdv8 3D points (dltdv_io.h)
  kJson,    // JSON with metadata (tracks_json.h)
};

// "csv", "xypts", "xyzpts" or "json"; throws Error(kInvalidArgument) otherwise.
TracksFormat ParseTracksFormat(const std::string& name);
const char* TracksFormatName(TracksFormat format);

// Writes the selected tracks and returns the files written. metadata.rig is
// required for kXypts (throws Error(kInvalidArgument) without it) and written
// into kJson. For the DLTdv8 formats `path` names the set (DltdvPrefix,
// dltdv_io.h: "run1", "run1.csv" and "run1_xypts.csv" all mean "run1"):
// kXypts writes what DLTdv8 loads together, <prefix>_xypts.csv,
// _xyzpts.csv, _xyzres.csv and _offsets.csv; kXyzpts writes
// <prefix>_xyzpts.csv; both add <prefix>_track_ids.csv, the track of each
// pt<k> column.
std::vector<std::string> ExportTracks(const std::string& path, TracksFormat format,
                                      const TrackSet& tracks, const TrackSelection& selection,
                                      const TracksMetadata& metadata);

// Reads tracks; the rig (may be null) triangulates xypts and projects
// xyzpts, and is required for xypts. Throws the reader's located errors; a
// failed import returns nothing, so the caller's tracks stay unchanged.
TrackSet ImportTracks(const std::string& path, TracksFormat format, const StereoRig* rig);

}  // namespace swarmtrack
