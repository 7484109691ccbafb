#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace swarmtrack {

// What a JSON export says about where its tracks come from.
struct TracksMetadata {
  std::string software_version;                          // SwarmTrack version that wrote the file
  std::string units = "m";                               // world unit of the 3D positions
  std::optional<StereoRig> rig;                          // the calibration, when known
  nlohmann::json parameters = nlohmann::json::object();  // detection/reconstruction parameters
};

struct TracksJson {
  TracksMetadata metadata;  // everything but the tracks
  TrackSet tracks;          // the tracks, exactly as written
};

// JSON export, version 1:
// {
//   "format": "swarmtrack-tracks", "version": 1,
//   "software": {"name": "SwarmTrack", "version": "0.1.0"},
//   "units": "m",
//   "rig": null | {"units", "weak", "F": [9, row-major],
//                  "cameras": [{"name", "image_width", "image_height",
//                               "K": [9], "dist": [5], "R": [9], "t": [3]}, left, right]},
//   "parameters": {...},
//   "tracks": [{"id": 7, "label": "", "points": [
//       {"frame": 120, "position": [x, y, z] | null, "left": [x, y] | null,
//        "right": [x, y] | null, "left_index": -1, "right_index": -1,
//        "flags": ["manual", "interpolated", "verified"]}]}]
// }
// Unknown positions are null (JSON has no NaN). Numbers are written with
// enough digits to read back exactly.
nlohmann::json TracksToJson(const TrackSet& tracks, const TracksMetadata& metadata);
void WriteTracksJson(const std::string& path, const TrackSet& tracks,
                     const TracksMetadata& metadata);

// Reads the JSON export. Throws Error(kParse) with the line for JSON syntax
// errors, Error(kParse) naming the key (e.g. "tracks[3].points[5].frame")
// for wrong types, missing keys, non-finite numbers, unknown flags, unsorted
// or duplicate frames and duplicate ids, and Error(kUnsupportedVersion) for
// a newer format version. Never returns a half-filled result.
TracksJson ReadTracksJson(const std::string& path);

}  // namespace swarmtrack
