#pragma once

#include "core/tracks/track_set.h"

#include <string>

namespace swarmtrack {

// The tracks CSV of formats.md:
//   track_id,frame,x,y,z,left_x,left_y,right_x,right_y,label,flags,left_index,right_index
// `left_index` and `right_index` (detection indices, empty for none) are
// SwarmTrack's additions at the end, as formats.md allows.
//
// Reading requires `track_id` and `frame`; x,y,z and each image pair are
// optional column groups, but a group is all there or all absent. Each row's
// group values are all numbers or all empty (empty x,y,z = weak calibration).
// Throws Error(kParse) naming the line and column for: bad or non-finite
// numbers, a negative or huge frame, partly empty groups, a row with no
// position at all, unknown flag words, a negative detection index or one
// without its image position, a label that differs within a track, a
// duplicate (track_id, frame), and rows not sorted by track_id then frame.
TrackSet ReadTracksCsv(const std::string& path);

// Writes every column above, numbers in shortest exact form, so reading back
// gives an equal TrackSet. Atomic (temporary file, then rename). Throws
// Error(kInvalidArgument) for a set the reader would reject (broken
// invariants, partly NaN or infinite coordinates, points without any
// position, unknown flag bits) and Error(kIo) when writing fails.
void WriteTracksCsv(const std::string& path, const TrackSet& tracks);

}  // namespace swarmtrack
