#pragma once

#include "core/tracks/track_set.h"

#include <string>
#include <vector>

namespace swarmtrack {

// Which tracks an export writes.
struct TrackSelection {
  enum class Kind {
    kAll,       // every track
    kVerified,  // only verified points; tracks without any are left out
    kIds,       // the tracks listed in `ids`
  };
  Kind kind = Kind::kAll;    // what to select
  std::vector<TrackId> ids;  // for kIds: the track ids, each present in the set

  // "all", "verified" or "ids:1,2,3". Throws Error(kInvalidArgument) naming
  // the bad part.
  static TrackSelection Parse(const std::string& text);
};

// The selected tracks (copies, in id order). Throws Error(kInvalidArgument)
// for an id that is not in the set.
TrackSet SelectTracks(const TrackSet& tracks, const TrackSelection& selection);

}  // namespace swarmtrack
