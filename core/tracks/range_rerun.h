#pragma once

#include "core/io/detections.h"
#include "core/tracks/track_set.h"

#include <vector>

namespace swarmtrack {

// A re-run of reconstruction on a frame range that keeps what a person has
// checked: verified tracks are never changed, and the detections they use are
// taken out of the re-run's input so that no blob is reconstructed twice.
//
// 1. PrepareRangeRerun cuts the detections of frames [first, last] out of the
//    recording, without the ones verified tracks use; frame 0 of the input is
//    frame `first` of the recording.
// 2. Any reconstruction runs on input.left / input.right.
// 3. MergeRangeRerun puts the result back: non-verified tracks lose their
//    points inside the range (a track left empty is dropped), the new tracks
//    are shifted to recording frames, their detection indices mapped back to
//    the recording's, and they get fresh ids after every kept id.

// True when any point of the track is marked verified: a person checked
// (part of) it, so a re-run leaves the whole track as it is.
bool IsVerifiedTrack(const Track& track);

struct RangeRerunOptions {
  // First and last frame of the range, inclusive; last < 0 = the last frame
  // with detections or track points.
  FrameIndex first = 0;
  FrameIndex last = -1;
  // A verified point uses the detection at its recorded index when that
  // detection lies within this distance of the point's image position, else
  // the nearest detection within this distance (hand-placed points, or
  // detections found again by a new detection run). Pixels.
  double match_radius_px = 1.5;

  // Problems in words; empty when valid.
  std::vector<std::string> Validate() const;
};

struct RangeRerunInput {
  FrameIndex first = 0;           // recording frame of input frame 0
  FrameIndex last = 0;            // recording frame of the last input frame
  DetectionSequence left, right;  // frames 0 .. last - first, without verified detections
  // Per input frame, the recording's detection index of each input detection.
  std::vector<std::vector<int>> left_index, right_index;
  int64_t excluded_left = 0;  // detections left out because verified tracks use them
  int64_t excluded_right = 0;
};

// Throws Error(kInvalidArgument) for invalid options or an empty range.
RangeRerunInput PrepareRangeRerun(const TrackSet& tracks, const DetectionSequence& left,
                                  const DetectionSequence& right, const RangeRerunOptions& options);

// The tracks after the re-run: `tracks` with the range replaced by `result`
// (tracks in input frames, as a reconstruction of input.left/right returns
// them). Throws Error(kInvalidArgument) when a result point lies outside the
// input's frames or names a detection the input does not have.
TrackSet MergeRangeRerun(const TrackSet& tracks, const RangeRerunInput& input,
                         const TrackSet& result);

}  // namespace swarmtrack
