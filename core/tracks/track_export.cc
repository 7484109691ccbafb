#include "core/tracks/track_export.h"

#include "core/base/error.h"
#include "core/tracks/dltdv_io.h"
#include "core/tracks/tracks_csv.h"

namespace swarmtrack {

TracksFormat ParseTracksFormat(const std::string& name) {
  if (name == "csv") return TracksFormat::kCsv;
  if (name == "xypts") return TracksFormat::kXypts;
  if (name == "xyzpts") return TracksFormat::kXyzpts;
  if (name == "json") return TracksFormat::kJson;
  throw Error(ErrorCode::kInvalidArgument,
              "unknown tracks format '" + name + "'; expected csv, xypts, xyzpts or json");
}

const char* TracksFormatName(TracksFormat format) {
  switch (format) {
    case TracksFormat::kCsv:
      return "csv";
    case TracksFormat::kXypts:
      return "xypts";
    case TracksFormat::kXyzpts:
      return "xyzpts";
    case TracksFormat::kJson:
      return "json";
  }
  return "?";
}

std::vector<std::string> ExportTracks(const std::string& path, TracksFormat format,
                                      const TrackSet& tracks, const TrackSelection& selection,
                                      const TracksMetadata& metadata) {
  const TrackSet selected = SelectTracks(tracks, selection);
  switch (format) {
    case TracksFormat::kCsv:
      WriteTracksCsv(path, selected);
      return {path};
    case TracksFormat::kXypts: {
      const DltdvFiles files = DltdvFileNames(DltdvPrefix(path));
      if (!metadata.rig) {
        throw Error(ErrorCode::kInvalidArgument,
                    "the xypts export needs the rig (its image heights flip y to DLT's "
                    "bottom-left origin)",
                    {files.xypts, 0, ""});
      }
      WriteDltdvXypts(files.xypts, selected, *metadata.rig);
      WriteDltdvXyzpts(files.xyzpts, selected);
      WriteDltdvXyzres(files.xyzres, selected, &*metadata.rig);
      WriteDltdvOffsets(files.offsets, selected);
      WriteDltdvTrackIds(files.track_ids, selected);
      return {files.xypts, files.xyzpts, files.xyzres, files.offsets, files.track_ids};
    }
    case TracksFormat::kXyzpts: {
      const DltdvFiles files = DltdvFileNames(DltdvPrefix(path));
      WriteDltdvXyzpts(files.xyzpts, selected);
      WriteDltdvTrackIds(files.track_ids, selected);
      return {files.xyzpts, files.track_ids};
    }
    case TracksFormat::kJson:
      WriteTracksJson(path, selected, metadata);
      return {path};
  }
  return {};
}

TrackSet ImportTracks(const std::string& path, TracksFormat format, const StereoRig* rig) {
  switch (format) {
    case TracksFormat::kCsv:
      return ReadTracksCsv(path);
    case TracksFormat::kXypts:
      if (rig == nullptr) {
        throw Error(ErrorCode::kInvalidArgument,
                    "importing xypts needs the rig (image heights, triangulation)", {path, 0, ""});
      }
      return ReadDltdvXypts(path, *rig);
    case TracksFormat::kXyzpts:
      return ReadDltdvXyzpts(path, rig);
    case TracksFormat::kJson:
      return ReadTracksJson(path).tracks;
  }
  return TrackSet();
}

}  // namespace swarmtrack
