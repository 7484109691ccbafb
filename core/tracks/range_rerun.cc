#include "core/tracks/range_rerun.h"

#include "core/base/error.h"
#include "core/io/csv.h"
#include "core/tracks/track_edits.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace swarmtrack {
namespace {

// The recording's detection that a verified point uses in one camera, or -1.
int UsedDetection(const std::vector<Detection>& detections, const Eigen::Vector2d& pixel,
                  int recorded_index, double radius_px) {
  const bool recorded = recorded_index >= 0 && recorded_index < static_cast<int>(detections.size());
  if (pixel.hasNaN()) return recorded ? recorded_index : -1;
  if (recorded) {
    const Detection& detection = detections[recorded_index];
    if (std::hypot(detection.x - pixel.x(), detection.y - pixel.y()) <= radius_px) {
      return recorded_index;
    }
  }
  return NearestDetection(detections, pixel, radius_px);
}

// One camera's input frames: the range without the detections marked used.
void CutCamera(const DetectionSequence& recording, FrameIndex first, FrameIndex last,
               const std::vector<std::vector<bool>>& used, DetectionSequence* input,
               std::vector<std::vector<int>>* original_index, int64_t* excluded) {
  const int frames = last - first + 1;
  input->frames.assign(frames, {});
  original_index->assign(frames, {});
  for (int f = 0; f < frames; ++f) {
    const FrameIndex frame = first + f;
    if (frame >= static_cast<int>(recording.frames.size())) continue;
    const std::vector<Detection>& detections = recording.frames[frame];
    for (size_t i = 0; i < detections.size(); ++i) {
      if (used[f][i]) {
        ++*excluded;
        continue;
      }
      input->frames[f].push_back(detections[i]);
      (*original_index)[f].push_back(static_cast<int>(i));
    }
  }
}

int MapIndex(int input_index, const std::vector<int>& original, TrackId id, FrameIndex frame,
             const char* camera) {
  if (input_index < 0) return -1;
  if (input_index >= static_cast<int>(original.size())) {
    throw Error(ErrorCode::kInvalidArgument,
                "re-run track " + std::to_string(id) + " names " + camera + " detection " +
                    std::to_string(input_index) + " at input frame " + std::to_string(frame) +
                    ", which has only " + std::to_string(original.size()));
  }
  return original[input_index];
}

}  // namespace

bool IsVerifiedTrack(const Track& track) { return track.VerifiedPoints() != Verification::kNone; }

std::vector<std::string> RangeRerunOptions::Validate() const {
  std::vector<std::string> problems;
  if (first < 0) problems.push_back("the first frame must be >= 0, got " + std::to_string(first));
  if (last >= 0 && last < first) {
    problems.push_back("the last frame (" + std::to_string(last) +
                       ") must be >= the first frame (" + std::to_string(first) +
                       "), or < 0 for the end");
  }
  if (!(match_radius_px > 0) || !std::isfinite(match_radius_px)) {
    problems.push_back("the match radius must be a positive number of pixels, got " +
                       FormatDouble(match_radius_px));
  }
  return problems;
}

RangeRerunInput PrepareRangeRerun(const TrackSet& tracks, const DetectionSequence& left,
                                  const DetectionSequence& right,
                                  const RangeRerunOptions& options) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  FrameIndex last = options.last;
  if (last < 0) {
    last = std::max({static_cast<FrameIndex>(left.frames.size()) - 1,
                     static_cast<FrameIndex>(right.frames.size()) - 1, tracks.MaxFrame()});
  }
  if (last < options.first) {
    throw Error(ErrorCode::kInvalidArgument,
                "the range starts at frame " + std::to_string(options.first) +
                    ", after the last frame of the recording (" + std::to_string(last) + ")");
  }
  RangeRerunInput input;
  input.first = options.first;
  input.last = last;
  const int frames = last - options.first + 1;

  // used[camera][input frame][recording index]
  std::vector<std::vector<bool>> used[2];
  const DetectionSequence* recordings[2] = {&left, &right};
  for (int camera = 0; camera < 2; ++camera) {
    used[camera].resize(frames);
    for (int f = 0; f < frames; ++f) {
      const FrameIndex frame = options.first + f;
      const auto& all = recordings[camera]->frames;
      used[camera][f].assign(frame < static_cast<int>(all.size()) ? all[frame].size() : 0, false);
    }
  }
  for (const Track& track : tracks.tracks()) {
    if (!IsVerifiedTrack(track)) continue;
    for (const TrackPoint& point : track.points) {
      if (point.frame < options.first || point.frame > last) continue;
      const int f = point.frame - options.first;
      for (int camera = 0; camera < 2; ++camera) {
        const auto& all = recordings[camera]->frames;
        if (point.frame >= static_cast<int>(all.size())) continue;
        const int index = UsedDetection(all[point.frame], camera == 0 ? point.left : point.right,
                                        camera == 0 ? point.left_index : point.right_index,
                                        options.match_radius_px);
        if (index >= 0) used[camera][f][index] = true;
      }
    }
  }
  CutCamera(left, options.first, last, used[0], &input.left, &input.left_index,
            &input.excluded_left);
  CutCamera(right, options.first, last, used[1], &input.right, &input.right_index,
            &input.excluded_right);
  return input;
}

TrackSet MergeRangeRerun(const TrackSet& tracks, const RangeRerunInput& input,
                         const TrackSet& result) {
  TrackSet merged;
  for (const Track& track : tracks.tracks()) {
    if (IsVerifiedTrack(track)) {
      merged.Add(track);
      continue;
    }
    Track kept{track.id, track.label, {}};
    for (const TrackPoint& point : track.points) {
      if (point.frame < input.first || point.frame > input.last) kept.points.push_back(point);
    }
    if (!kept.empty()) merged.Add(std::move(kept));
  }
  const int frames = input.last - input.first + 1;
  TrackId next_id = merged.NextFreeId();
  for (const Track& track : result.tracks()) {
    Track placed{next_id, track.label, {}};
    for (TrackPoint point : track.points) {
      if (point.frame < 0 || point.frame >= frames) {
        throw Error(ErrorCode::kInvalidArgument,
                    "re-run track " + std::to_string(track.id) + " has a point at input frame " +
                        std::to_string(point.frame) + ", outside the " + std::to_string(frames) +
                        " frames of the range");
      }
      point.left_index =
          MapIndex(point.left_index, input.left_index[point.frame], track.id, point.frame, "left");
      point.right_index = MapIndex(point.right_index, input.right_index[point.frame], track.id,
                                   point.frame, "right");
      point.frame += input.first;
      placed.points.push_back(point);
    }
    if (placed.empty()) continue;
    merged.Add(std::move(placed));
    ++next_id;
  }
  return merged;
}

}  // namespace swarmtrack
