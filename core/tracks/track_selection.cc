#include "core/tracks/track_selection.h"

#include "core/base/error.h"
#include "core/io/csv.h"

#include <string_view>

namespace swarmtrack {

TrackSelection TrackSelection::Parse(const std::string& text) {
  TrackSelection selection;
  if (text == "all") return selection;
  if (text == "verified") {
    selection.kind = Kind::kVerified;
    return selection;
  }
  const std::string prefix = "ids:";
  if (text.compare(0, prefix.size(), prefix) != 0) {
    throw Error(ErrorCode::kInvalidArgument,
                "selection '" + text + "': expected all, verified or ids:1,2,3");
  }
  selection.kind = Kind::kIds;
  std::string_view rest = std::string_view(text).substr(prefix.size());
  while (true) {
    const size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    int64_t id = 0;
    if (!ParseInt(item, &id) || id < 0) {
      throw Error(ErrorCode::kInvalidArgument, "selection '" + text + "': '" + std::string(item) +
                                                   "' is not a track id (an integer >= 0)");
    }
    selection.ids.push_back(id);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return selection;
}

TrackSet SelectTracks(const TrackSet& tracks, const TrackSelection& selection) {
  TrackSet selected;
  switch (selection.kind) {
    case TrackSelection::Kind::kAll:
      return tracks;
    case TrackSelection::Kind::kVerified:
      for (const Track& track : tracks.tracks()) {
        Track verified{track.id, track.label, {}};
        for (const TrackPoint& point : track.points) {
          if (point.HasFlag(kFlagVerified)) verified.points.push_back(point);
        }
        if (!verified.empty()) selected.Add(std::move(verified));
      }
      return selected;
    case TrackSelection::Kind::kIds:
      for (const TrackId id : selection.ids) {
        const Track* track = tracks.Find(id);
        if (track == nullptr) {
          throw Error(ErrorCode::kInvalidArgument,
                      "selection: there is no track " + std::to_string(id));
        }
        if (selected.Find(id) == nullptr) selected.Add(*track);
      }
      return selected;
  }
  return selected;
}

}  // namespace swarmtrack
