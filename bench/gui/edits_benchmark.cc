// Issue 8's edit latency in the real main window: each proofreading edit and
// each undo on 1000 tracks x 1000 frames, through the Document's undo stack,
// INCLUDING the view updates (track table, 3D line chunks and spheres, image
// overlays, timeline). Run it under xvfb-run (docs/benchmarks.md, "Track
// edits").
//
// Two timings per edit:
// - `Do/<edit>` and `Undo/<edit>`: the command (computing the edit, applying
//   it, every view's update of its data) up to the return of push()/undo();
// - the same with `/paint`: also the repaint that follows (one pass of the
//   event loop: image views and the 3D view's render under llvmpipe).
// `Replace/whole-set` is the old path for comparison: a command that swaps
// the whole TrackSet, after which every view rebuilds everything.
#include "app/edit_actions.h"
#include "app/main_window.h"
#include "core/geometry/protocol_rig.h"
#include "core/tracks/track_edits.h"
#include "widgets/document/document.h"
#include "widgets/document/document_commands.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QApplication>
#include <QTest>
#include <QUndoStack>
#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <memory>

namespace swarmtrack {
namespace {

constexpr int kTracks = 1000;
constexpr int kFrames = 1000;
constexpr TrackId kEdited = 500;  // mid-set, so the table inserts and erases mid-model

MainWindow* g_window = nullptr;

// 1000 full tracks seen by the protocol rig; track 500 misses frames 400-599.
TrackSet MakeTracks(const StereoRig& rig) {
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
      point.left = rig.left.Project(point.position);
      point.right = rig.right.Project(point.position);
      track.points.push_back(point);
    }
    set.Add(std::move(track));
  }
  return set;
}

Document* Doc() { return g_window->document(); }
EditActions* Actions() { return g_window->editActions(); }

// One edit as the GUI makes it: select, then the action's code path.
using Perform = std::function<void()>;

void Prepare(const QSet<TrackId>& selection, FrameIndex frame) {
  Doc()->setCurrentFrame(frame);
  Doc()->setSelection(selection);
  QApplication::processEvents();
}

void RunDo(benchmark::State& state, const QSet<TrackId>& selection, FrameIndex frame,
           const Perform& perform, bool paint) {
  QUndoStack* stack = Doc()->undoStack();
  stack->clear();
  for (auto _ : state) {
    state.PauseTiming();
    Prepare(selection, frame);
    state.ResumeTiming();
    perform();
    if (paint) QApplication::processEvents();
    state.PauseTiming();
    if (stack->index() != 1) state.SkipWithError("the edit was refused");
    stack->undo();
    stack->clear();
    QApplication::processEvents();
    state.ResumeTiming();
  }
}

void RunUndo(benchmark::State& state, const QSet<TrackId>& selection, FrameIndex frame,
             const Perform& perform, bool paint) {
  QUndoStack* stack = Doc()->undoStack();
  stack->clear();
  for (auto _ : state) {
    state.PauseTiming();
    Prepare(selection, frame);
    perform();
    if (stack->index() != 1) state.SkipWithError("the edit was refused");
    QApplication::processEvents();
    state.ResumeTiming();
    stack->undo();
    if (paint) QApplication::processEvents();
    state.PauseTiming();
    stack->clear();
    state.ResumeTiming();
  }
}

void PushCorrectPoint() {
  const TrackPoint& point = *Doc()->tracks().Find(kEdited)->At(300);
  PointEditOptions options;
  options.snap_radius_px = 5;
  PointEditResult result = CorrectPoint(Doc()->tracks(), *Doc()->rig(), kEdited, 300, View::kLeft,
                                        point.left + Eigen::Vector2d(3, -2),
                                        &Doc()->detectionsAt(View::kLeft, 300), options);
  Doc()->undoStack()->push(new TrackEditCommand(Doc(), std::move(result.edit), "Move a point"));
}

void PushAddPoint() {
  const StereoRig& rig = *Doc()->rig();
  const Eigen::Vector3d world(0.41, 0.62, 0.48);
  PointEditOptions options;
  options.snap_radius_px = 5;
  PointEditResult result = AddPoint(
      Doc()->tracks(), rig, std::nullopt, 300, rig.left.Project(world), rig.right.Project(world),
      &Doc()->detectionsAt(View::kLeft, 300), &Doc()->detectionsAt(View::kRight, 300), options);
  Doc()->undoStack()->push(new TrackEditCommand(Doc(), std::move(result.edit), "Add a point"));
}

struct EditCase {
  const char* name;
  QSet<TrackId> selection;
  FrameIndex frame;
  Perform perform;
};

std::vector<EditCase> Cases() {
  MergeOptions merge;
  merge.overlap = MergeOverlap::kAverage;
  merge.join_gaps = true;
  return {
      {"Split", {kEdited}, 300, [] { Actions()->splitSelected(); }},
      {"Merge(average,join)",
       {kEdited, kEdited + 1},
       300,
       [merge] { Actions()->mergeSelected(merge); }},
      {"Swap", {kEdited, kEdited + 1}, 500, [] { Actions()->swapSelected(); }},
      {"Relabel(new id)",
       {kEdited},
       300,
       [] { Actions()->relabel(kEdited, 5000, std::string("queen")); }},
      {"Delete", {kEdited}, 300, [] { Actions()->deleteSelected(); }},
      {"DeletePoints(100-200)", {kEdited}, 300, [] { Actions()->deletePoints(kEdited, 100, 200); }},
      {"Verify", {kEdited}, 300, [] { Actions()->setSelectedVerified(true); }},
      {"CorrectPoint", {kEdited}, 300, [] { PushCorrectPoint(); }},
      {"AddPoint(new track)", {}, 300, [] { PushAddPoint(); }},
      {"InterpolateGap(200 frames,cubic)",
       {kEdited},
       450,
       [] { Actions()->interpolateSelectedGap(InterpolationMethod::kCatmullRom); }},
  };
}

void RegisterAll() {
  for (const EditCase& c : Cases()) {
    for (bool paint : {false, true}) {
      const std::string suffix = paint ? "/paint" : "";
      benchmark::RegisterBenchmark(("Do/" + std::string(c.name) + suffix).c_str(),
                                   [c, paint](benchmark::State& state) {
                                     RunDo(state, c.selection, c.frame, c.perform, paint);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(("Undo/" + std::string(c.name) + suffix).c_str(),
                                   [c, paint](benchmark::State& state) {
                                     RunUndo(state, c.selection, c.frame, c.perform, paint);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  // The old path: one command swapping the whole set, every view rebuilt.
  benchmark::RegisterBenchmark("Replace/whole-set",
                               [](benchmark::State& state) {
                                 TrackSet copy = Doc()->tracks();
                                 for (auto _ : state) {
                                   Doc()->replaceTracks(copy, "Replace");
                                   state.PauseTiming();
                                   Doc()->undoStack()->undo();
                                   Doc()->undoStack()->clear();
                                   QApplication::processEvents();
                                   state.ResumeTiming();
                                 }
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  using namespace swarmtrack;
  VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackBench");
  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return 1;
  g_window = &window;
  const StereoRig rig = MakeProtocolRig();
  window.document()->setRig(rig, "protocol");
  window.document()->loadTracks(MakeTracks(rig));
  window.document()->setCurrentFrame(300);
  QTest::qWait(200);
  RegisterAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
