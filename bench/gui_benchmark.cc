// Issue 7's GUI frame rates, under Xvfb's software OpenGL (llvmpipe):
// rotating the 3D view with 1000 tracks x 1000 frames, and stepping frames
// with every overlay on 300 tracks in both image views plus the 3D view.
// Run it under xvfb-run (docs/benchmarks.md, "GUI").
//
// Each benchmark reports `fps` (frames per wall-clock second) and
// `frames_per_cpu_s` (frames per second of this process's CPU time, which
// includes llvmpipe's rasterizer threads but not the X server's). On a
// shared, loaded machine the CPU figure is the one that does not depend on
// the load.
#include "core/geometry/protocol_rig.h"
#include "core/io/video_source.h"
#include "core/simulation/renderer.h"
#include "core/simulation/simulator.h"
#include "widgets/document/document.h"
#include "widgets/image_views/image_overlays.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/scene/rig_display.h"
#include "widgets/scene/scene_view.h"
#include "widgets/scene/track_display.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QSplitter>
#include <QTest>
#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>

namespace swarmtrack {
namespace {

constexpr double kAzimuthStepDegrees = 2;  // one mouse-drag step of the trackball

double ProcessCpuSeconds() {
  timespec time{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &time);
  return static_cast<double>(time.tv_sec) + 1e-9 * static_cast<double>(time.tv_nsec);
}

// Wall and process CPU time over a benchmark's timed loop, reported as rates.
class FrameClock {
 public:
  FrameClock() : wall_(std::chrono::steady_clock::now()), cpu_(ProcessCpuSeconds()) {}

  void Report(benchmark::State& state) const {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
    const double cpu = ProcessCpuSeconds() - cpu_;
    const double frames = static_cast<double>(state.iterations());
    state.counters["fps"] = frames / wall;
    state.counters["frames_per_cpu_s"] = frames / cpu;
  }

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

// One track per simulated object over every frame (seeded, protocol rig),
// with its projections, so the set has exactly objects x frames points.
TrackSet SwarmTracks(const SimulationResult& simulation) {
  TrackSet tracks;
  const int objects = static_cast<int>(simulation.states.front().size());
  for (int object = 0; object < objects; ++object) {
    Track track;
    track.id = object;
    track.points.reserve(simulation.states.size());
    for (size_t frame = 0; frame < simulation.states.size(); ++frame) {
      TrackPoint point;
      point.frame = static_cast<FrameIndex>(frame);
      point.position = simulation.states[frame][object].position;
      point.left = simulation.rig.left.Project(point.position);
      point.right = simulation.rig.right.Project(point.position);
      track.points.push_back(point);
    }
    tracks.Add(std::move(track));
  }
  return tracks;
}

SimulationOptions Scenario(int objects, int frames) {
  SimulationOptions options;
  options.num_objects = objects;
  options.frames = frames;
  options.speed = 0.01;
  options.seed = 7;
  return options;
}

void WaitUntilShown(QWidget* widget) {
  widget->show();
  if (!QTest::qWaitForWindowExposed(widget)) std::cerr << "bench_gui: the window is not exposed\n";
  // Let layouts settle and GL initialize.
  QTest::qWait(300);
}

// Counts the paint events of some widgets, to wait for real frames: Qt paints
// a window's dirty widgets in one pass, composes and swaps, as in the app.
class PaintCounter : public QObject {
 public:
  void Watch(QWidget* widget) {
    widget->installEventFilter(this);
    counts_[widget] = 0;
    reset_counts_[widget] = 0;
    paint_nanoseconds_[widget] = 0;
  }

  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint) ++counts_[watched];
    return false;
  }
  // Called by TimingApplication with the time a paint event took to deliver
  // (the widget's own drawing, not Qt's composition of the window).
  void AddPaintTime(QObject* widget, qint64 nanoseconds) {
    auto it = paint_nanoseconds_.find(widget);
    if (it != paint_nanoseconds_.end()) it->second += nanoseconds;
  }

  // Mean milliseconds per paint of `widget` since the last Reset().
  double MeanPaintMilliseconds(QWidget* widget) const {
    const int paints = counts_.at(widget) - reset_counts_.at(widget);
    return paints == 0 ? 0.0 : paint_nanoseconds_.at(widget) * 1e-6 / paints;
  }
  void ResetPaintTimes() {
    reset_counts_ = counts_;
    for (auto& [widget, nanoseconds] : paint_nanoseconds_) nanoseconds = 0;
  }

  // Runs the event loop (sleeping while idle) until every watched widget has
  // been painted again; false after 10 s without that.
  bool WaitForFrame() {
    const std::map<QObject*, int> before = counts_;
    QElapsedTimer timer;
    timer.start();
    const auto painted = [&] {
      for (const auto& [widget, count] : counts_) {
        if (count == before.at(widget)) return false;
      }
      return true;
    };
    while (!painted()) {
      if (timer.elapsed() > 10000) return false;
      QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 100);
    }
    return true;
  }

 private:
  std::map<QObject*, int> counts_;
  std::map<QObject*, int> reset_counts_;
  std::map<QObject*, qint64> paint_nanoseconds_;
};

// Times the delivery of paint events (filters included, which is where a
// QGraphicsView's viewport is drawn) for the PaintCounter in use.
class TimingApplication : public QApplication {
 public:
  using QApplication::QApplication;
  PaintCounter* counter = nullptr;

  // Window repaints (paint of every dirty widget, composition and swap).
  int update_requests = 0;
  qint64 update_request_nanoseconds = 0;

  bool notify(QObject* receiver, QEvent* event) override {
    const bool paint = event->type() == QEvent::Paint;
    const bool window_update = event->type() == QEvent::UpdateRequest && receiver->isWidgetType() &&
                               static_cast<QWidget*>(receiver)->isWindow();
    if (!counter || !(paint || window_update)) return QApplication::notify(receiver, event);
    QElapsedTimer timer;
    timer.start();
    const bool handled = QApplication::notify(receiver, event);
    if (paint) {
      counter->AddPaintTime(receiver, timer.nsecsElapsed());
    } else {
      ++update_requests;
      update_request_nanoseconds += timer.nsecsElapsed();
    }
    return handled;
  }
};

TimingApplication* App() { return static_cast<TimingApplication*>(qApp); }

// --- rotating the 3D view ------------------------------------------------------------

struct RotationScene {
  Document document;
  SceneView view;
  std::unique_ptr<TrackDisplay> tracks;
  std::unique_ptr<RigDisplay> rig;

  RotationScene(const SimulationResult& simulation, int width, int height) {
    tracks = std::make_unique<TrackDisplay>(&document, &view);
    rig = std::make_unique<RigDisplay>(&document, &view);
    document.setRig(simulation.rig, "protocol-rig.yml");
    document.loadTracks(SwarmTracks(simulation));
    document.setCurrentFrame(document.frameCount() / 2);
    view.setVolume(0, 0, 0, 1, 1, 1);
    view.setUnits("m");
    view.resize(width, height);
    WaitUntilShown(&view);
    drag_x_ = view.width() / 2;
  }
  ~RotationScene() {
    tracks.reset();
    rig.reset();
  }

  // Left-button drag events as Qt delivers them: the trackball style turns
  // the camera (2 degrees per 8 px on an 800 px wide view) and asks for a
  // render; the view draws its interactive level of detail meanwhile.
  void Press() { SendMouse(QEvent::MouseButtonPress, Qt::LeftButton, Qt::LeftButton); }
  void Drag() {
    const int width = view.width();
    step_ = drag_x_ + step_ > width * 3 / 4 || drag_x_ + step_ < width / 4 ? -step_ : step_;
    drag_x_ += step_;
    SendMouse(QEvent::MouseMove, Qt::NoButton, Qt::LeftButton);
  }
  void Release() { SendMouse(QEvent::MouseButtonRelease, Qt::LeftButton, Qt::NoButton); }

  // A camera change outside a drag: the still, full-detail picture.
  void Rotate() {
    view.renderer()->GetActiveCamera()->Azimuth(kAzimuthStepDegrees);
    view.renderer()->ResetCameraClippingRange();
    view.requestRender();
  }

 private:
  void SendMouse(QEvent::Type type, Qt::MouseButton button, Qt::MouseButtons buttons) {
    const QPointF local(drag_x_, view.height() / 2.0);
    QMouseEvent event(type, local, view.mapToGlobal(local), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(&view, &event);
  }

  int drag_x_ = 0;
  int step_ = 8;
};

const SimulationResult& LargeSwarm() {
  static const SimulationResult simulation = Simulate(Scenario(1000, 1000));
  return simulation;
}

// Full Qt frames through the event loop while the user drags the camera:
// VTK render, blit into Qt's framebuffer, composition and swap.
void BM_Rotate3D(benchmark::State& state) {
  RotationScene scene(LargeSwarm(), static_cast<int>(state.range(0)),
                      static_cast<int>(state.range(1)));
  state.SetLabel(std::to_string(scene.tracks->lineCount()) + " polylines, " +
                 std::to_string(scene.tracks->sphereCount()) + " spheres");
  PaintCounter paints;
  paints.Watch(&scene.view);
  // A user drags again and again: the view adapts its moving picture
  // (resolution within a drag, line detail between drags) to reach its frame
  // time. Measure the adapted state.
  for (int warm_up_drag = 0; warm_up_drag < 3; ++warm_up_drag) {
    scene.Press();
    for (int move = 0; move < 15; ++move) {
      scene.Drag();
      paints.WaitForFrame();
    }
    scene.Release();
    paints.WaitForFrame();
  }
  scene.Press();
  FrameClock clock;
  for (auto _ : state) {
    scene.Drag();
    if (!paints.WaitForFrame()) state.SkipWithError("the 3D view was not repainted");
  }
  clock.Report(state);
  state.counters["render_scale"] = scene.view.interactionRenderScale();
  state.counters["lod_points"] = static_cast<double>(scene.view.interactiveLod().pointBudget());
  state.counters["lod_stride"] = scene.view.interactiveLod().stride();
  // SWARMTRACK_BENCH_PICTURES=DIR saves the last moving picture and the
  // still one after the release, to see what the adaptation costs.
  const char* pictures = std::getenv("SWARMTRACK_BENCH_PICTURES");
  const std::string size = std::to_string(state.range(0)) + "x" + std::to_string(state.range(1));
  if (pictures)
    scene.view.grabFramebuffer().save(
        QString::fromStdString(std::string(pictures) + "/rotate-moving-" + size + ".png"));
  scene.Release();
  paints.WaitForFrame();
  if (pictures)
    scene.view.grabFramebuffer().save(
        QString::fromStdString(std::string(pictures) + "/rotate-still-" + size + ".png"));
}
BENCHMARK(BM_Rotate3D)
    ->Args({800, 600})
    ->Args({1200, 900})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// Full-detail frames after camera changes outside a drag (the picture the
// view settles on when the mouse is released).
void BM_Render3DStill(benchmark::State& state) {
  RotationScene scene(LargeSwarm(), static_cast<int>(state.range(0)),
                      static_cast<int>(state.range(1)));
  PaintCounter paints;
  paints.Watch(&scene.view);
  FrameClock clock;
  for (auto _ : state) {
    scene.Rotate();
    if (!paints.WaitForFrame()) state.SkipWithError("the 3D view was not repainted");
  }
  clock.Report(state);
}
BENCHMARK(BM_Render3DStill)
    ->Args({800, 600})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// vtkRenderWindow::Render() alone at full detail, waited for with glFinish:
// the VTK part of a still frame.
void BM_Rotate3DRenderOnly(benchmark::State& state) {
  RotationScene scene(LargeSwarm(), static_cast<int>(state.range(0)),
                      static_cast<int>(state.range(1)));
  vtkGenericOpenGLRenderWindow* window = scene.view.renderWindow();
  FrameClock clock;
  for (auto _ : state) {
    scene.Rotate();
    window->Render();
    window->WaitForCompletion();
  }
  clock.Report(state);
  QApplication::processEvents();
}
BENCHMARK(BM_Rotate3DRenderOnly)
    ->Args({800, 600})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// --- stepping frames --------------------------------------------------------------------

constexpr int kStepObjects = 300;
constexpr int kStepFrames = 100;

struct SteppingData {
  SimulationResult simulation;
  std::vector<cv::Mat> left_images, right_images;
  std::filesystem::path png_dir;  // the same frames as PNG files

  SteppingData() {
    SimulationOptions options = Scenario(kStepObjects, kStepFrames);
    options.render = true;
    simulation = Simulate(options);
    png_dir = std::filesystem::temp_directory_path() /
              ("swarmtrack_bench_gui_" + std::to_string(::getpid()));
    for (View view : {View::kLeft, View::kRight}) {
      const std::filesystem::path dir = png_dir / (view == View::kLeft ? "left" : "right");
      std::filesystem::create_directories(dir);
      auto& images = view == View::kLeft ? left_images : right_images;
      for (int frame = 0; frame < kStepFrames; ++frame) {
        images.push_back(RenderSimulationFrame(simulation, options, frame, view));
        char name[32];
        std::snprintf(name, sizeof(name), "%06d.png", frame);
        cv::imwrite((dir / name).string(), images.back());
      }
    }
  }
  ~SteppingData() { std::filesystem::remove_all(png_dir); }
};

const SteppingData& StepData() {
  static const SteppingData data;
  return data;
}

// The workspace's central area: both image views beside the 3D view, every
// overlay on (detections, markers with ids, trails of 10 frames).
struct SteppingScene {
  Document document;
  QWidget window;
  StereoViewPanel* images;
  SceneView* scene;
  std::unique_ptr<TrackDisplay> tracks;
  std::unique_ptr<RigDisplay> rig;

  explicit SteppingScene(bool png_sources) {
    const SteppingData& data = StepData();
    images = new StereoViewPanel(&document);
    scene = new SceneView;
    tracks = std::make_unique<TrackDisplay>(&document, scene);
    rig = std::make_unique<RigDisplay>(&document, scene);
    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(images);
    splitter->addWidget(scene);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 1);
    auto* layout = new QHBoxLayout(&window);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(splitter);

    document.setRig(data.simulation.rig, "protocol-rig.yml");
    if (png_sources) {
      document.setFrameSources(OpenImageSequence((data.png_dir / "left").string()),
                               OpenImageSequence((data.png_dir / "right").string()));
    } else {
      document.setFrameSources(std::make_shared<MemoryFrameSource>("left", data.left_images),
                               std::make_shared<MemoryFrameSource>("right", data.right_images));
    }
    document.loadDetections(View::kLeft, data.simulation.left);
    document.loadDetections(View::kRight, data.simulation.right);
    document.loadTracks(data.simulation.truth);
    for (ImageView::Layer layer :
         {ImageView::Layer::kDetections, ImageView::Layer::kMarkers, ImageView::Layer::kTrails}) {
      images->setLayerVisible(layer, true);
    }
    images->setShowLabels(true);
    images->setTrailLength(10);
    window.resize(1500, 700);
    WaitUntilShown(&window);
    // As in the main window: the image views take two thirds.
    splitter->setSizes({1000, 500});
    QTest::qWait(100);
  }
  ~SteppingScene() {
    tracks.reset();
    rig.reset();
  }

  void Label(benchmark::State& state) const {
    ImageView* left = images->imageView(View::kLeft);
    state.SetLabel(std::to_string(left->markerLayer()->count()) + " markers/view, views " +
                   std::to_string(left->width()) + "x" + std::to_string(left->height()) +
                   " x2 + 3D " + std::to_string(scene->width()) + "x" +
                   std::to_string(scene->height()));
  }
};

// setCurrentFrame, then the event loop until both image views and the 3D
// view (current-frame spheres) are painted, as during playback.
void StepFrames(benchmark::State& state, bool png_sources) {
  SteppingScene scene(png_sources);
  PaintCounter paints;
  paints.Watch(scene.images->imageView(View::kLeft)->viewport());
  paints.Watch(scene.images->imageView(View::kRight)->viewport());
  paints.Watch(scene.scene);
  FrameIndex frame = 0;
  paints.ResetPaintTimes();
  App()->counter = &paints;
  App()->update_requests = 0;
  App()->update_request_nanoseconds = 0;
  FrameClock clock;
  qint64 set_frame_nanoseconds = 0;
  for (auto _ : state) {
    frame = (frame + 1) % kStepFrames;
    QElapsedTimer set_frame_timer;
    set_frame_timer.start();
    scene.document.setCurrentFrame(frame);
    set_frame_nanoseconds += set_frame_timer.nsecsElapsed();
    if (!paints.WaitForFrame()) state.SkipWithError("a view was not repainted");
  }
  clock.Report(state);
  App()->counter = nullptr;
  // The views' updates to the new frame (images, overlays, 3D data), before painting.
  state.counters["set_frame_ms"] =
      set_frame_nanoseconds * 1e-6 / static_cast<double>(state.iterations());
  // Where a frame's time goes: each view's own drawing, wall-clock ms.
  state.counters["left_paint_ms"] =
      paints.MeanPaintMilliseconds(scene.images->imageView(View::kLeft)->viewport());
  state.counters["right_paint_ms"] =
      paints.MeanPaintMilliseconds(scene.images->imageView(View::kRight)->viewport());
  state.counters["scene_paint_ms"] = paints.MeanPaintMilliseconds(scene.scene);
  // The window's repaints: all paints, Qt's composition and the swap.
  const double frames = static_cast<double>(state.iterations());
  state.counters["window_repaints"] = App()->update_requests / frames;
  state.counters["window_repaint_ms"] = App()->update_request_nanoseconds * 1e-6 / frames;
  scene.Label(state);
}

void BM_StepFramesMemorySource(benchmark::State& state) { StepFrames(state, false); }
BENCHMARK(BM_StepFramesMemorySource)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// The demo's case: frames decoded from PNG folders on every step.
void BM_StepFramesPngFolders(benchmark::State& state) { StepFrames(state, true); }
BENCHMARK(BM_StepFramesPngFolders)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  swarmtrack::VtkViewWidget::SetUpDefaultSurfaceFormat();
  swarmtrack::TimingApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
