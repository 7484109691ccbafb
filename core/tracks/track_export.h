#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_selection.h"
#include "core/tracks/track_set.h"
#include "core/tracks/tracks_json.h"

#include <string>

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

// Writes the selected tracks. metadata.rig is required for kXypts (throws
// Error(kInvalidArgument) without it) and written into kJson.
void ExportTracks(const std::string& path, TracksFormat format, const TrackSet& tracks,
                  const TrackSelection& selection, const TracksMetadata& metadata);

// Reads tracks; the rig (may be null) triangulates xypts and projects
// xyzpts, and is required for xypts. Throws the reader's located errors; a
// failed import returns nothing, so the caller's tracks stay unchanged.
TrackSet ImportTracks(const std::string& path, TracksFormat format, const StereoRig* rig);

}  // namespace swarmtrack
