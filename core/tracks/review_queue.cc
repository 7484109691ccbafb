#include "core/tracks/review_queue.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace swarmtrack {
namespace {

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// A measured amount: one decimal below 10 of a unit, none above; three
// significant digits when the unit is unknown (world units without a rig).
std::string Amount(double value, const std::string& unit) {
  if (unit.empty()) return Format("%.3g", value);
  return Format(std::abs(value) < 10 ? "%.1f" : "%.0f", value);
}

std::string Ids(const std::vector<TrackId>& ids) {
  std::string text;
  for (TrackId id : ids) text += (text.empty() ? "" : " and ") + std::to_string(id);
  return text;
}

// Distance in px from a pixel to the nearest border of its image.
double BorderDistance(const Camera& camera, const Eigen::Vector2d& pixel) {
  return std::min({pixel.x() + 0.5, camera.width - 0.5 - pixel.x(), pixel.y() + 0.5,
                   camera.height - 0.5 - pixel.y()});
}

// How far inside a point is: in margins (the smallest over the image borders
// and the volume's faces), and that nearest distance in px or world units.
struct Inside {
  double margins = std::numeric_limits<double>::infinity();  // +inf when nothing is known
  double distance = 0;
  bool image = false;  // distance is to an image border (px)
};

Inside InsideOf(const TrackPoint& point, const StereoRig* rig, const Eigen::Vector3d& lo,
                const Eigen::Vector3d& hi, const ReviewOptions& options) {
  Inside inside;
  const auto consider = [&](double distance, double margin, bool image) {
    if (distance / margin < inside.margins) inside = {distance / margin, distance, image};
  };
  if (rig != nullptr) {
    if (point.HasLeft())
      consider(BorderDistance(rig->left, point.left), options.border_margin_px, true);
    if (point.HasRight()) {
      consider(BorderDistance(rig->right, point.right), options.border_margin_px, true);
    }
  }
  if (point.HasPosition() && !lo.hasNaN() && !hi.hasNaN()) {
    consider(std::min((point.position - lo).minCoeff(), (hi - point.position).minCoeff()),
             options.volume_margin, false);
  }
  return inside;
}

// Kinetic deviation at points[i] (the paper's E_k), in units of its eps_k; NaN when undefined.
double KineticScore(const Track& track, size_t i, const ReviewOptions& options, bool* in_image) {
  *in_image = false;
  const int needed = options.kinetic_model == ReviewKineticModel::kNearestNeighbor ? 1 : 2;
  if (i < static_cast<size_t>(needed)) return std::nan("");
  for (int j = 1; j <= needed; ++j) {
    if (track.points[i - j].frame != track.points[i].frame - j) return std::nan("");
  }
  const TrackPoint& p0 = track.points[i];
  const TrackPoint& p1 = track.points[i - 1];
  const TrackPoint& p2 = track.points[needed == 2 ? i - 2 : i - 1];
  const auto deviation = [&](const auto& x0, const auto& x1, const auto& x2) {
    return needed == 1 ? (x0 - x1).norm() : (2 * x1 - x2 - x0).norm();
  };
  if (p0.HasPosition() && p1.HasPosition() && p2.HasPosition()) {
    return deviation(p0.position, p1.position, p2.position) / options.eps_k;
  }
  double score = std::nan("");
  *in_image = true;
  if (p0.HasLeft() && p1.HasLeft() && p2.HasLeft()) {
    score = deviation(p0.left, p1.left, p2.left) / options.eps_k_px;
  }
  if (p0.HasRight() && p1.HasRight() && p2.HasRight()) {
    const double right = deviation(p0.right, p1.right, p2.right) / options.eps_k_px;
    score = std::isnan(score) ? right : std::max(score, right);
  }
  return score;
}

// A per-frame finding before runs are merged; described only if it survives.
struct RawItem {
  ReviewKind kind;
  FrameIndex frame;
  TrackId a, b;               // b = a for one-track items
  double badness;             // the worst frame of a run has the largest
  double measure;             // the calibration measure (ReviewErrorProbability)
  double value;               // what was measured: deviation, error (px) or distance
  bool in_image;              // value is in pixels (points without 3D)
  FrameIndex last_frame = 0;  // filled by MergeRuns
};

// Keeps the worst item of each run of frames with the same kind and tracks;
// frames at most `max_gap(kind)` apart belong to one run.
template <typename MaxGap>
std::vector<RawItem> MergeRuns(std::vector<RawItem> items, MaxGap max_gap) {
  std::sort(items.begin(), items.end(), [](const RawItem& x, const RawItem& y) {
    return std::tie(x.kind, x.a, x.b, x.frame) < std::tie(y.kind, y.a, y.b, y.frame);
  });
  std::vector<RawItem> merged;
  for (const RawItem& item : items) {
    if (!merged.empty() && merged.back().kind == item.kind && merged.back().a == item.a &&
        merged.back().b == item.b && item.frame <= merged.back().last_frame + max_gap(item.kind)) {
      const FrameIndex run_last = item.frame;
      if (item.badness > merged.back().badness) merged.back() = item;
      merged.back().last_frame = run_last;
      continue;
    }
    merged.push_back(item);
    merged.back().last_frame = item.frame;
  }
  return merged;
}

// An entry of one frame's sweep: a track's point and its sort key.
struct Present {
  TrackId id;
  const TrackPoint* point;
  double key;  // x of the 3D point, or of the left image position
};

// Pairs closer than `threshold` among `present` (sorted by key): a sweep
// over the key, so each frame costs O(n log n + close pairs in the window).
template <typename Distance, typename Report>
void SweepPairs(std::vector<Present>* present, double threshold, Distance distance, Report report) {
  std::sort(present->begin(), present->end(),
            [](const Present& a, const Present& b) { return a.key < b.key; });
  for (size_t i = 0; i < present->size(); ++i) {
    for (size_t j = i + 1; j < present->size() && (*present)[j].key - (*present)[i].key < threshold;
         ++j) {
      const double d = distance(*(*present)[i].point, *(*present)[j].point);
      if (d < threshold) report((*present)[i], (*present)[j], d);
    }
  }
}

bool Stopped(const StopToken* stop) { return stop != nullptr && stop->StopRequested(); }

// False when stopped.
bool FindCloseApproaches(const TrackSet& tracks, const ReviewOptions& options,
                         const StopToken* stop, std::vector<RawItem>* items) {
  const FrameIndex last = tracks.MaxFrame();
  if (last < 0) return true;
  std::vector<std::vector<Present>> in_3d(static_cast<size_t>(last) + 1);
  std::vector<std::vector<Present>> in_2d(static_cast<size_t>(last) + 1);
  for (const Track& track : tracks.tracks()) {
    for (const TrackPoint& point : track.points) {
      if (point.HasPosition()) {
        in_3d[point.frame].push_back({track.id, &point, point.position.x()});
      } else if (point.HasLeft() && point.HasRight()) {
        in_2d[point.frame].push_back({track.id, &point, point.left.x()});
      }
    }
  }
  for (FrameIndex frame = 0; frame <= last; ++frame) {
    if (Stopped(stop)) return false;
    const auto report = [&](bool in_image, double threshold) {
      return [=](const Present& p, const Present& q, double distance) {
        items->push_back({ReviewKind::kCloseApproach, frame, std::min(p.id, q.id),
                          std::max(p.id, q.id), -distance / threshold, distance / threshold,
                          distance, in_image});
      };
    };
    SweepPairs(
        &in_3d[frame], options.close_distance,
        [](const TrackPoint& p, const TrackPoint& q) { return (p.position - q.position).norm(); },
        report(false, options.close_distance));
    // Points without 3D: close in both images.
    SweepPairs(
        &in_2d[frame], options.close_distance_px,
        [](const TrackPoint& p, const TrackPoint& q) {
          return std::max((p.left - q.left).norm(), (p.right - q.right).norm());
        },
        report(true, options.close_distance_px));
  }
  return true;
}

// A track's end (or start) that may be one half of a broken track.
struct Endpoint {
  TrackId id;
  FrameIndex frame;
  const TrackPoint* point;
  Eigen::Vector3d velocity;                       // per frame, world; NaN when unknown
  Eigen::Vector2d velocity_left, velocity_right;  // per frame, px; NaN when unknown
};

Eigen::Vector3d NaN3() { return Eigen::Vector3d::Constant(ReviewOptions::kNaN); }
Eigen::Vector2d NaN2() { return Eigen::Vector2d::Constant(ReviewOptions::kNaN); }

// The endpoint at points[i], with the velocity from its neighbour points[j].
Endpoint MakeEndpoint(const Track& track, size_t i, size_t j) {
  Endpoint e{track.id, track.points[i].frame, &track.points[i], NaN3(), NaN2(), NaN2()};
  if (j >= track.size() || i == j) return e;
  const TrackPoint& p = track.points[i];
  const TrackPoint& q = track.points[j];
  const double dt = p.frame - q.frame;
  e.velocity = (p.position - q.position) / dt;
  e.velocity_left = (p.left - q.left) / dt;
  e.velocity_right = (p.right - q.right) / dt;
  return e;
}

// How far (in units of the link threshold) the start `s` lies from where the
// end `e` would be at s's frame: at constant velocity, or where it ended (an
// object that turned, as at a wall), whichever is nearer; +inf when they
// cannot be compared. *distance and *in_image tell the raw
// distance between the two points, for the words.
double LinkMeasure(const Endpoint& e, const Endpoint& s, const ReviewOptions& options,
                   double* distance, bool* in_image) {
  const double dt = s.frame - e.frame;
  const auto predict = [dt](const auto& x, const auto& v) { return v.hasNaN() ? x : x + v * dt; };
  if (e.point->HasPosition() && s.point->HasPosition()) {
    *in_image = false;
    *distance = (s.point->position - e.point->position).norm();
    return std::min(*distance,
                    (s.point->position - predict(e.point->position, e.velocity)).norm()) /
           options.link_distance;
  }
  if (e.point->HasLeft() && e.point->HasRight() && s.point->HasLeft() && s.point->HasRight()) {
    *in_image = true;
    *distance =
        std::max((s.point->left - e.point->left).norm(), (s.point->right - e.point->right).norm());
    return std::min(*distance,
                    std::max((s.point->left - predict(e.point->left, e.velocity_left)).norm(),
                             (s.point->right - predict(e.point->right, e.velocity_right)).norm())) /
           options.link_distance_px;
  }
  return std::numeric_limits<double>::infinity();
}

// A bin of the calibration: measures up to `upper` have this probability.
struct CalibrationBin {
  double upper;
  double probability;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// The probability tables: what the score means. Each probability is
// (at_error + 1) / (places + 2) over the places of its bin (a bin with fewer
// than 5 places pooled with the bins below it, or with its whole kind), in
// the queues of the TRAINING recordings only: `swarmtrack simulate --objects
// 150 --frames 200 --seed S` (the demo's swarm) for S = 2, 3, 4,
// reconstructed by `swarmtrack reconstruct` with the defaults, and counted by
// `swarmtrack review --truth truth.csv --calibration-csv` over every place
// (min_score 0). A place is at an error when it involves a track that follows
// a ground-truth track with an error within 5 frames of where that error is,
// or a track that follows no object (core/evaluation/review_scoring.h). The
// demo (seed 1) and the held-out seeds 5-16 were not used. Reproduce with
// bench/review_queue.sh, which prints this table; docs/benchmarks.md
// ("Review queue") has the counts. Jumps beyond eps_k never happened in the
// training queues: their 0.5 is the prior of no data.
const std::vector<CalibrationBin>& CalibrationTable(ReviewKind kind) {
  static const std::vector<CalibrationBin> kStart = {
      {3, 0.857}, {6, 0.875}, {12, 0.889}, {kInf, 0.889}};
  static const std::vector<CalibrationBin> kEnd = {
      {3, 0.909}, {6, 0.857}, {12, 0.857}, {kInf, 0.857}};
  static const std::vector<CalibrationBin> kJump = {
      {2, 0.500}, {4, 0.500}, {8, 0.500}, {kInf, 0.500}};
  static const std::vector<CalibrationBin> kReprojection = {
      {2, 0.016}, {4, 0.060}, {8, 0.059}, {kInf, 0.059}};
  static const std::vector<CalibrationBin> kClose = {
      {0.25, 0.263}, {0.5, 0.163}, {0.75, 0.101}, {kInf, 0.085}};
  static const std::vector<CalibrationBin> kShort = {
      {1, 0.714}, {3, 0.727}, {6, 0.800}, {kInf, 0.889}};
  static const std::vector<CalibrationBin> kBroken = {
      {0.25, 0.947}, {0.5, 0.898}, {0.75, 0.842}, {kInf, 0.769}};
  switch (kind) {
    case ReviewKind::kTrackStart:
      return kStart;
    case ReviewKind::kTrackEnd:
      return kEnd;
    case ReviewKind::kKineticOutlier:
      return kJump;
    case ReviewKind::kReprojectionError:
      return kReprojection;
    case ReviewKind::kCloseApproach:
      return kClose;
    case ReviewKind::kShortTrack:
      return kShort;
    case ReviewKind::kBrokenTrack:
      return kBroken;
  }
  return kShort;
}

std::string Frames(long long count) { return CountWords(count, "frame", "frames"); }

// The English line of an item whose fields are filled.
std::string Describe(const ReviewItem& item) {
  const std::string name = "track " + std::to_string(item.track_ids.front());
  const std::string at = " at frame " + std::to_string(item.frame);
  const std::string amount = Amount(item.value, item.unit);
  const std::string value = item.unit.empty() ? amount : amount + " " + item.unit;
  switch (item.kind) {
    case ReviewKind::kTrackStart:
    case ReviewKind::kTrackEnd: {
      const bool start = item.kind == ReviewKind::kTrackStart;
      return name + (start ? " starts" : " ends") + at + ", " + value +
             (item.unit == "px" ? " from the image border" : " inside the volume") +
             (start ? ", with no track ending just before" : ", with no track starting just after");
    }
    case ReviewKind::kKineticOutlier:
      return name + " jumps " + value + at + " (" + Format("%.1f", item.measure) +
             " times the jump limit)";
    case ReviewKind::kReprojectionError:
      return name + " reprojects " + value + " from its image positions" + at;
    case ReviewKind::kCloseApproach:
      return "tracks " + Ids(item.track_ids) + " come within " + value + at;
    case ReviewKind::kShortTrack:
      return name + " has only " +
             CountWords(static_cast<long long>(item.value), "point", "points");
    case ReviewKind::kBrokenTrack: {
      const int gap = item.last_frame - item.frame;
      const std::string when = gap == 0  ? " in the same frame"
                               : gap > 0 ? " " + Frames(gap) + " later"
                                         : " " + Frames(-gap) + " earlier";
      return "track " + std::to_string(item.ended) + " ends" + at + "; track " +
             std::to_string(item.started) + " starts" + when + " " + value + " away";
    }
  }
  return name;
}

}  // namespace

const char* ReviewKindName(ReviewKind kind) {
  switch (kind) {
    case ReviewKind::kTrackStart:
      return "track start";
    case ReviewKind::kTrackEnd:
      return "track end";
    case ReviewKind::kKineticOutlier:
      return "jump";
    case ReviewKind::kReprojectionError:
      return "reprojection error";
    case ReviewKind::kCloseApproach:
      return "close approach";
    case ReviewKind::kShortTrack:
      return "short track";
    case ReviewKind::kBrokenTrack:
      return "broken track";
  }
  return "?";
}

std::string CountWords(long long count, const char* singular, const char* plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

std::string FormatLength(double value, const std::string& unit, double* shown_value,
                         std::string* shown_unit) {
  double shown = value;
  std::string shown_as = unit;
  if (unit == "m" && std::abs(value) < 1) {
    shown = value * 1000;
    shown_as = "mm";
  }
  if (shown_value) *shown_value = shown;
  if (shown_unit) *shown_unit = shown_as;
  const std::string amount = Amount(shown, shown_as);
  return shown_as.empty() ? amount : amount + " " + shown_as;
}

double ReviewErrorProbability(ReviewKind kind, double measure) {
  for (const CalibrationBin& bin : CalibrationTable(kind)) {
    if (measure <= bin.upper) return bin.probability;
  }
  return CalibrationTable(kind).back().probability;
}

void ReviewCalibrationBins(ReviewKind kind, std::vector<double>* upper_edges) {
  upper_edges->clear();
  for (const CalibrationBin& bin : CalibrationTable(kind)) upper_edges->push_back(bin.upper);
}

std::vector<std::string> ReviewOptions::Validate() const {
  std::vector<std::string> problems;
  const auto positive = [&](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value)) {
      problems.push_back(std::string(name) + " must be a positive number, got " +
                         Format("%g", value));
    }
  };
  positive(border_margin_px, "border_margin_px");
  positive(volume_margin, "volume_margin");
  positive(eps_k, "eps_k");
  positive(eps_k_px, "eps_k_px");
  positive(max_reprojection_px, "max_reprojection_px");
  positive(close_distance, "close_distance");
  positive(close_distance_px, "close_distance_px");
  positive(link_distance, "link_distance");
  positive(link_distance_px, "link_distance_px");
  if (min_track_length < 0) problems.push_back("min_track_length must be >= 0");
  if (link_max_gap < 0) problems.push_back("link_max_gap must be >= 0");
  if (link_max_overlap < 0) problems.push_back("link_max_overlap must be >= 0");
  if (!(min_score >= 0 && min_score <= 1)) problems.push_back("min_score must be in 0..1");
  if (max_items < 0) problems.push_back("max_items must be >= 0 (0 = all)");
  if (volume_min.hasNaN() != volume_max.hasNaN() ||
      (!volume_min.hasNaN() && !volume_min.allFinite()) ||
      (!volume_max.hasNaN() && !volume_max.allFinite())) {
    problems.push_back("volume_min and volume_max must both be finite, or both unset (NaN)");
  } else if (!volume_min.hasNaN() && (volume_max - volume_min).minCoeff() <= 0) {
    problems.push_back("volume_max must exceed volume_min on every axis");
  }
  return problems;
}

namespace {

// Pairs each track end with the start that most likely continues it (the
// nearest to the end's constant-velocity prediction, within the link
// thresholds, each end and start used once, best pairs first). Fills *linked
// with the items and marks the paired ends and starts.
void LinkBrokenTracks(const std::vector<Endpoint>& ends, const std::vector<Endpoint>& starts,
                      const ReviewOptions& options, const std::string& world_unit,
                      std::vector<ReviewItem>* linked, std::vector<char>* end_used,
                      std::vector<char>* start_used) {
  std::multimap<FrameIndex, size_t> starts_by_frame;
  for (size_t j = 0; j < starts.size(); ++j) starts_by_frame.emplace(starts[j].frame, j);
  struct Candidate {
    double measure, distance;
    bool in_image;
    size_t end, start;
  };
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < ends.size(); ++i) {
    const Endpoint& e = ends[i];
    for (auto it = starts_by_frame.lower_bound(e.frame - options.link_max_overlap);
         it != starts_by_frame.end() && it->first <= e.frame + options.link_max_gap; ++it) {
      const Endpoint& s = starts[it->second];
      if (s.id == e.id) continue;
      double distance = 0;
      bool in_image = false;
      const double measure = LinkMeasure(e, s, options, &distance, &in_image);
      if (measure < 1) candidates.push_back({measure, distance, in_image, i, it->second});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& x, const Candidate& y) {
    return std::tie(x.measure, ends[x.end].id, starts[x.start].id) <
           std::tie(y.measure, ends[y.end].id, starts[y.start].id);
  });
  for (const Candidate& c : candidates) {
    if ((*end_used)[c.end] || (*start_used)[c.start]) continue;
    (*end_used)[c.end] = (*start_used)[c.start] = 1;
    const Endpoint& e = ends[c.end];
    const Endpoint& s = starts[c.start];
    ReviewItem item;
    item.kind = ReviewKind::kBrokenTrack;
    item.frame = e.frame;
    item.last_frame = s.frame;
    item.ended = e.id;
    item.started = s.id;
    item.track_ids = {std::min(e.id, s.id), std::max(e.id, s.id)};
    item.measure = c.measure;
    FormatLength(c.distance, c.in_image ? "px" : world_unit, &item.value, &item.unit);
    linked->push_back(std::move(item));
  }
}

// False when stopped; then *out is left empty.
bool Build(const TrackSet& tracks, const StereoRig* rig, const ReviewOptions& options,
           const StopToken* stop, std::vector<ReviewItem>* out) {
  out->clear();
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  Eigen::Vector3d lo = options.volume_min, hi = options.volume_max;
  FrameIndex first_frame = std::numeric_limits<FrameIndex>::max(), last_frame = -1;
  if (lo.hasNaN()) {
    lo.setConstant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const Track& track : tracks.tracks()) {
      for (const TrackPoint& point : track.points) {
        if (!point.HasPosition()) continue;
        lo = lo.cwiseMin(point.position);
        hi = hi.cwiseMax(point.position);
      }
    }
    if (!lo.allFinite()) lo = hi = Eigen::Vector3d::Constant(ReviewOptions::kNaN);
  }
  for (const Track& track : tracks.tracks()) {
    if (track.empty()) continue;
    first_frame = std::min(first_frame, track.FirstFrame());
    last_frame = std::max(last_frame, track.LastFrame());
  }
  const std::string world_unit = rig != nullptr ? rig->units : std::string();

  std::vector<RawItem> runs;       // merged per run of frames
  std::vector<ReviewItem> single;  // one per track
  std::vector<Endpoint> ends, starts;
  const bool metric = rig != nullptr && rig->HasMetric();
  for (const Track& track : tracks.tracks()) {
    if (Stopped(stop)) return false;
    if (track.empty()) continue;
    // An object present from the first frame, or to the last, was there all
    // along: only the others are ends and starts.
    if (track.FirstFrame() > first_frame) starts.push_back(MakeEndpoint(track, 0, 1));
    if (track.LastFrame() < last_frame) {
      ends.push_back(MakeEndpoint(track, track.size() - 1, track.size() - 2));
    }
    if (static_cast<int>(track.size()) < options.min_track_length) {
      ReviewItem item;
      item.kind = ReviewKind::kShortTrack;
      item.frame = track.FirstFrame();
      item.last_frame = track.LastFrame();
      item.track_ids = {track.id};
      item.measure = item.value = static_cast<double>(track.size());
      single.push_back(std::move(item));
    }
    for (size_t i = 0; i < track.size(); ++i) {
      const TrackPoint& point = track.points[i];
      bool in_image = false;
      const double kinetic = KineticScore(track, i, options, &in_image);
      if (kinetic > 1) {
        runs.push_back({ReviewKind::kKineticOutlier, point.frame, track.id, track.id, kinetic,
                        kinetic, kinetic * (in_image ? options.eps_k_px : options.eps_k),
                        in_image});
      }
      if (metric && point.HasPosition() && !point.HasFlag(kFlagInterpolated) &&
          rig->left.IsInFront(point.position) && rig->right.IsInFront(point.position)) {
        double error = 0;
        if (point.HasLeft()) error = (rig->left.Project(point.position) - point.left).norm();
        if (point.HasRight()) {
          error = std::max(error, (rig->right.Project(point.position) - point.right).norm());
        }
        if (error > options.max_reprojection_px) {
          const double ratio = error / options.max_reprojection_px;
          runs.push_back({ReviewKind::kReprojectionError, point.frame, track.id, track.id, ratio,
                          ratio, error, true});
        }
      }
    }
  }
  if (!FindCloseApproaches(tracks, options, stop, &runs)) return false;

  std::vector<ReviewItem> items;
  // The same two tracks close again within this many frames: one approach.
  constexpr FrameIndex kApproachGap = 10;
  for (const RawItem& raw : MergeRuns(std::move(runs), [](ReviewKind kind) {
         return kind == ReviewKind::kCloseApproach ? kApproachGap : 1;
       })) {
    ReviewItem item;
    item.kind = raw.kind;
    item.frame = raw.frame;
    item.last_frame = raw.last_frame;
    item.track_ids =
        raw.a == raw.b ? std::vector<TrackId>{raw.a} : std::vector<TrackId>{raw.a, raw.b};
    item.measure = raw.measure;
    if (raw.kind == ReviewKind::kReprojectionError || raw.in_image) {
      item.value = raw.value;
      item.unit = "px";
    } else {
      FormatLength(raw.value, world_unit, &item.value, &item.unit);
    }
    items.push_back(std::move(item));
  }

  // Ends and starts: first the pairs that are one object in two tracks, then
  // the rest when they lie inside the volume, away from the image borders.
  std::vector<char> end_used(ends.size(), 0), start_used(starts.size(), 0);
  LinkBrokenTracks(ends, starts, options, world_unit, &items, &end_used, &start_used);
  const auto add_endpoint = [&](const Endpoint& endpoint, ReviewKind kind) {
    const Inside inside = InsideOf(*endpoint.point, rig, lo, hi, options);
    if (!(inside.margins > 1) || !std::isfinite(inside.margins)) return;
    ReviewItem item;
    item.kind = kind;
    item.frame = item.last_frame = endpoint.frame;
    item.track_ids = {endpoint.id};
    item.measure = inside.margins;
    if (inside.image) {
      item.value = inside.distance;
      item.unit = "px";
    } else {
      FormatLength(inside.distance, world_unit, &item.value, &item.unit);
    }
    items.push_back(std::move(item));
  };
  for (size_t i = 0; i < ends.size(); ++i) {
    if (!end_used[i]) add_endpoint(ends[i], ReviewKind::kTrackEnd);
  }
  for (size_t j = 0; j < starts.size(); ++j) {
    if (!start_used[j]) add_endpoint(starts[j], ReviewKind::kTrackStart);
  }
  items.insert(items.end(), std::make_move_iterator(single.begin()),
               std::make_move_iterator(single.end()));

  std::vector<ReviewItem> kept;
  for (ReviewItem& item : items) {
    item.score = ReviewErrorProbability(item.kind, item.measure);
    if (item.score < options.min_score) continue;
    item.description = Describe(item);
    kept.push_back(std::move(item));
  }
  std::sort(kept.begin(), kept.end(), [](const ReviewItem& a, const ReviewItem& b) {
    return std::make_tuple(-a.score, a.frame, a.kind, a.track_ids) <
           std::make_tuple(-b.score, b.frame, b.kind, b.track_ids);
  });
  if (options.max_items > 0 && static_cast<int>(kept.size()) > options.max_items) {
    kept.resize(options.max_items);
  }
  *out = std::move(kept);
  return true;
}

}  // namespace

std::vector<ReviewItem> BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                                         const ReviewOptions& options) {
  std::vector<ReviewItem> items;
  Build(tracks, rig, options, nullptr, &items);
  return items;
}

RunStatus BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                           const ReviewOptions& options, const StopToken& stop,
                           std::vector<ReviewItem>* items) {
  if (Build(tracks, rig, options, &stop, items)) return RunStatus::kSuccess;
  items->clear();
  return RunStatus::kCancelled;
}

}  // namespace swarmtrack
