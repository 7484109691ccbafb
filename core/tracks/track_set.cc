#include "core/tracks/track_set.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace swarmtrack {
namespace {

bool SameOrBothNaN(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

template <int N>
bool SameOrBothNaN(const Eigen::Matrix<double, N, 1>& a, const Eigen::Matrix<double, N, 1>& b) {
  for (int i = 0; i < N; ++i) {
    if (!SameOrBothNaN(a[i], b[i])) return false;
  }
  return true;
}

bool FrameLess(const TrackPoint& point, FrameIndex frame) { return point.frame < frame; }
bool IdLess(const Track& track, TrackId id) { return track.id < id; }

}  // namespace

bool TrackPoint::operator==(const TrackPoint& other) const {
  return frame == other.frame && SameOrBothNaN(position, other.position) &&
         SameOrBothNaN(left, other.left) && SameOrBothNaN(right, other.right) &&
         left_index == other.left_index && right_index == other.right_index && flags == other.flags;
}

FrameIndex Track::FirstFrame() const {
  ST_CHECK(!points.empty(), "FirstFrame of an empty track");
  return points.front().frame;
}

FrameIndex Track::LastFrame() const {
  ST_CHECK(!points.empty(), "LastFrame of an empty track");
  return points.back().frame;
}

const TrackPoint* Track::At(FrameIndex frame) const {
  const auto it = std::lower_bound(points.begin(), points.end(), frame, FrameLess);
  return it != points.end() && it->frame == frame ? &*it : nullptr;
}

TrackPoint* Track::At(FrameIndex frame) {
  return const_cast<TrackPoint*>(static_cast<const Track&>(*this).At(frame));
}

Verification Track::VerifiedPoints() const {
  const auto verified = std::count_if(points.begin(), points.end(), [](const TrackPoint& point) {
    return point.HasFlag(kFlagVerified);
  });
  if (verified == 0) return Verification::kNone;
  return static_cast<size_t>(verified) == points.size() ? Verification::kAll : Verification::kSome;
}

void Track::SetPoint(const TrackPoint& point) {
  const auto it = std::lower_bound(points.begin(), points.end(), point.frame, FrameLess);
  if (it != points.end() && it->frame == point.frame) {
    *it = point;
  } else {
    points.insert(it, point);
  }
}

bool Track::RemovePoint(FrameIndex frame) {
  const auto it = std::lower_bound(points.begin(), points.end(), frame, FrameLess);
  if (it == points.end() || it->frame != frame) return false;
  points.erase(it);
  return true;
}

std::vector<std::string> Track::CheckInvariants() const {
  std::vector<std::string> problems;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].frame < 0) {
      problems.push_back("track " + std::to_string(id) + " has a point at negative frame " +
                         std::to_string(points[i].frame));
    }
    if (i > 0 && points[i].frame <= points[i - 1].frame) {
      problems.push_back("track " + std::to_string(id) + ": frame " +
                         std::to_string(points[i].frame) + " follows frame " +
                         std::to_string(points[i - 1].frame) +
                         " (points must be sorted by unique frame)");
    }
  }
  return problems;
}

bool Track::operator==(const Track& other) const {
  return id == other.id && label == other.label && points == other.points;
}

Track* TrackSet::Find(TrackId id) {
  return const_cast<Track*>(static_cast<const TrackSet&>(*this).Find(id));
}

const Track* TrackSet::Find(TrackId id) const {
  const auto it = std::lower_bound(tracks_.begin(), tracks_.end(), id, IdLess);
  return it != tracks_.end() && it->id == id ? &*it : nullptr;
}

void TrackSet::Add(Track track) {
  const std::vector<std::string> problems = track.CheckInvariants();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  if (tracks_.empty() || tracks_.back().id < track.id) {
    tracks_.push_back(std::move(track));
    return;
  }
  const auto it = std::lower_bound(tracks_.begin(), tracks_.end(), track.id, IdLess);
  if (it != tracks_.end() && it->id == track.id) {
    throw Error(ErrorCode::kInvalidArgument,
                "a track with id " + std::to_string(track.id) + " already exists");
  }
  tracks_.insert(it, std::move(track));
}

bool TrackSet::Remove(TrackId id) {
  const auto it = std::lower_bound(tracks_.begin(), tracks_.end(), id, IdLess);
  if (it == tracks_.end() || it->id != id) return false;
  tracks_.erase(it);
  return true;
}

TrackId TrackSet::NextFreeId() const { return tracks_.empty() ? 0 : tracks_.back().id + 1; }

FrameIndex TrackSet::MaxFrame() const {
  FrameIndex max_frame = -1;
  for (const Track& track : tracks_) {
    if (!track.empty()) max_frame = std::max(max_frame, track.LastFrame());
  }
  return max_frame;
}

int64_t TrackSet::PointCount() const {
  int64_t count = 0;
  for (const Track& track : tracks_) count += static_cast<int64_t>(track.size());
  return count;
}

std::vector<std::string> TrackSet::CheckInvariants() const {
  std::vector<std::string> problems;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (i > 0 && tracks_[i].id <= tracks_[i - 1].id) {
      problems.push_back("track id " + std::to_string(tracks_[i].id) + " follows id " +
                         std::to_string(tracks_[i - 1].id) + " (ids must be sorted and unique)");
    }
    for (std::string& problem : tracks_[i].CheckInvariants()) {
      problems.push_back(std::move(problem));
    }
  }
  return problems;
}

std::string FormatPointFlags(uint8_t flags) {
  std::string text;
  const auto append = [&](const char* word) {
    text += (text.empty() ? "" : "|") + std::string(word);
  };
  for (const PointFlagWord& word : kPointFlagWords) {
    if (flags & word.flag) append(word.word);
  }
  return text;
}

std::optional<PointFlag> ParsePointFlag(std::string_view word) {
  for (const PointFlagWord& known : kPointFlagWords) {
    if (word == known.word) return known.flag;
  }
  return std::nullopt;
}

std::string PointFlagWordList() {
  std::string text;
  constexpr size_t kCount = std::size(kPointFlagWords);
  for (size_t i = 0; i < kCount; ++i) {
    text += i == 0 ? "" : (i + 1 == kCount ? " or " : ", ");
    text += kPointFlagWords[i].word;
  }
  return text;
}

}  // namespace swarmtrack
