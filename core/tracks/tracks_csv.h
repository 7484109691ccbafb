#pragma once

#include "core/tracks/track_set.h"

#include <iosfwd>
#include <memory>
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

class CsvWriter;

// The same file, one track at a time, as a reconstruction finishes them, so
// the output never has to fit in memory. The header goes out at once. For an
// atomic file, write to the stream of WriteFileAtomically (core/io/atomic_file.h).
class TracksCsvWriter {
 public:
  // `path` only names the file in errors.
  TracksCsvWriter(std::ostream& out, std::string path);
  ~TracksCsvWriter();
  TracksCsvWriter(const TracksCsvWriter&) = delete;
  TracksCsvWriter& operator=(const TracksCsvWriter&) = delete;

  // Appends the track's rows. Throws Error(kInvalidArgument) as WriteTracksCsv
  // does for a track the reader would reject, and for an id that is not
  // greater than the previous track's.
  void Write(const Track& track);
  int64_t tracks_written() const { return tracks_; }

 private:
  friend void WriteTracksCsv(const std::string& path, const TrackSet& tracks);
  void WriteRows(const Track& track);  // no checks: the caller made them

  std::unique_ptr<CsvWriter> csv_;
  std::string path_;
  TrackId last_id_ = 0;
  int64_t tracks_ = 0;
};

}  // namespace swarmtrack
