// Each track edit and its undo on 1000 tracks x 1000 frames (issue 8: well
// under 50 ms each, before the GUI's view updates). "Do" times computing the
// edit and applying it; "Undo" times RevertEdit alone.
#include "core/geometry/protocol_rig.h"
#include "core/tracks/review_queue.h"
#include "core/tracks/track_edits.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>

namespace swarmtrack {
namespace {

constexpr int kTracks = 1000;
constexpr int kFrames = 1000;
constexpr TrackId kEdited = 500;  // mid-set, so inserts and erases move half the tracks

const StereoRig& Rig() {
  static const StereoRig rig = MakeProtocolRig();
  return rig;
}

// 1000 full tracks; track 500 misses frames 400-599 (a gap to interpolate).
const TrackSet& Tracks() {
  static const TrackSet tracks = [] {
    TrackSet set;
    for (TrackId id = 0; id < kTracks; ++id) {
      Track track{id, "", {}};
      track.points.reserve(kFrames);
      for (FrameIndex f = 0; f < kFrames; ++f) {
        if (id == kEdited && f >= 400 && f < 600) continue;
        const double t = 0.01 * f + 0.37 * static_cast<double>(id);
        TrackPoint point;
        point.frame = f;
        point.position = Eigen::Vector3d(0.5 + 0.4 * std::cos(t), 0.5 + 0.4 * std::sin(1.1 * t),
                                         0.5 + 0.3 * std::sin(0.7 * t));
        point.left = Rig().left.Project(point.position);
        point.right = Rig().right.Project(point.position);
        track.points.push_back(point);
      }
      set.Add(std::move(track));
    }
    return set;
  }();
  return tracks;
}

using MakeEdit = std::function<TrackEdit(const TrackSet&)>;

void Do(benchmark::State& state, const MakeEdit& make) {
  TrackSet tracks = Tracks();
  for (auto _ : state) {
    const TrackEdit edit = make(tracks);
    ApplyEdit(&tracks, edit);
    state.PauseTiming();
    RevertEdit(&tracks, edit);
    state.ResumeTiming();
  }
}

void Undo(benchmark::State& state, const MakeEdit& make) {
  TrackSet tracks = Tracks();
  const TrackEdit edit = make(tracks);
  for (auto _ : state) {
    state.PauseTiming();
    ApplyEdit(&tracks, edit);
    state.ResumeTiming();
    RevertEdit(&tracks, edit);
  }
}

TrackEdit Split(const TrackSet& t) { return SplitTrack(t, kEdited, 300); }
TrackEdit Merge(const TrackSet& t) {
  MergeOptions options;
  options.overlap = MergeOverlap::kAverage;
  options.join_gaps = true;
  return MergeTracks(t, kEdited + 1, kEdited, options, &Rig());
}
TrackEdit Swap(const TrackSet& t) { return SwapTracks(t, kEdited, kEdited + 1, 500); }
TrackEdit Relabel(const TrackSet& t) { return RelabelTrack(t, kEdited, 5000, std::string("x")); }
TrackEdit Delete(const TrackSet& t) { return DeleteTrack(t, kEdited); }
TrackEdit DeleteRange(const TrackSet& t) { return DeletePoints(t, kEdited, 100, 200); }
TrackEdit Verify(const TrackSet& t) { return SetVerified(t, kEdited, true); }
TrackEdit Correct(const TrackSet& t) {
  const Eigen::Vector2d pixel = t.Find(kEdited)->At(300)->left + Eigen::Vector2d(1.5, -0.5);
  return CorrectPoint(t, Rig(), kEdited, 300, View::kLeft, pixel, nullptr, {}).edit;
}
TrackEdit Add(const TrackSet& t) {
  const Eigen::Vector3d target(0.5, 0.5, 0.5);
  return AddPoint(t, Rig(), kEdited, 450, Rig().left.Project(target), Rig().right.Project(target),
                  nullptr, nullptr, {})
      .edit;
}
TrackEdit InterpolateLinear(const TrackSet& t) {
  return InterpolateGap(t, kEdited, 450, InterpolationMethod::kLinear, &Rig());
}
TrackEdit InterpolateCatmullRom(const TrackSet& t) {
  return InterpolateGap(t, kEdited, 450, InterpolationMethod::kCatmullRom, &Rig());
}
TrackEdit InterpolateNatural(const TrackSet& t) {
  return InterpolateGap(t, kEdited, 450, InterpolationMethod::kNaturalCubic, &Rig());
}

#define EDIT_BENCHMARKS(name)                                                                 \
  BENCHMARK_CAPTURE(Do, name, &name)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime(); \
  BENCHMARK_CAPTURE(Undo, name, &name)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()

EDIT_BENCHMARKS(Split);
EDIT_BENCHMARKS(Merge);
EDIT_BENCHMARKS(Swap);
EDIT_BENCHMARKS(Relabel);
EDIT_BENCHMARKS(Delete);
EDIT_BENCHMARKS(DeleteRange);
EDIT_BENCHMARKS(Verify);
EDIT_BENCHMARKS(Correct);
EDIT_BENCHMARKS(Add);
EDIT_BENCHMARKS(InterpolateLinear);
EDIT_BENCHMARKS(InterpolateCatmullRom);
EDIT_BENCHMARKS(InterpolateNatural);

// The whole review queue of the same set (GUI: recomputed after edits, or in the background).
void ReviewQueue(benchmark::State& state) {
  const TrackSet& tracks = Tracks();
  size_t items = 0;
  for (auto _ : state) {
    const std::vector<ReviewItem> queue = BuildReviewQueue(tracks, &Rig(), ReviewOptions());
    items = queue.size();
  }
  state.counters["items"] = static_cast<double>(items);
}
BENCHMARK(ReviewQueue)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
