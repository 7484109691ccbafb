// Issue 11's GUI stress case: 10,000 tracks in the real main window. Each
// track has 100 points; their starts are spread over 2000 frames, so about
// 500 tracks are alive at a frame (1,000,000 points in all). Run it under
// xvfb-run (docs/benchmarks.md, "Stress"):
//   BM_OpenTracks   File > Open Tracks on the 10,000-track CSV, up to the first repaint;
//   BM_StepFrame    one frame forward with every view repainted (the arrow key's path);
//   BM_SelectTrack  selecting one track (table row, 3D highlight, overlays), repainted.
// Counters: process_cpu_ms (CPU of the whole process per iteration, llvmpipe's
// threads included; "CPU" is the main thread's), peak_mib (VmHWM) and rss_mib
// (VmRSS) after the case, first_open_peak_mib (the peak after the first open).
// BM_StepFrame and BM_SelectTrack open the file first when run alone.
#include "app/main_window.h"
#include "core/geometry/protocol_rig.h"
#include "core/tracks/tracks_csv.h"
#include "widgets/document/document.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QApplication>
#include <QTest>
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace swarmtrack {
namespace {

constexpr int kTracks = 10000;
constexpr int kLength = 100;
constexpr int kStartSpread = 2000;

MainWindow* g_window = nullptr;
std::string g_tracks_path;

double StatusMiB(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(std::string(key).size())) / 1024.0;
  }
  return 0;
}

// CPU time of the whole process, llvmpipe's rendering threads included.
double ProcessCpuSeconds() {
  timespec time{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &time);
  return static_cast<double>(time.tv_sec) + 1e-9 * static_cast<double>(time.tv_nsec);
}

void ReportProcessCpu(benchmark::State& state, double start) {
  state.counters["process_cpu_ms"] =
      1000 * (ProcessCpuSeconds() - start) / static_cast<double>(state.iterations());
}

void ReportMemory(benchmark::State& state) {
  state.counters["peak_mib"] = StatusMiB("VmHWM:");
  state.counters["rss_mib"] = StatusMiB("VmRSS:");
}

TrackSet MakeTracks(const StereoRig& rig) {
  TrackSet set;
  for (TrackId id = 0; id < kTracks; ++id) {
    Track track{id, "", {}};
    const FrameIndex start = (id * 7919) % kStartSpread;  // spread, deterministic
    for (FrameIndex f = start; f < start + kLength; ++f) {
      const double t = 0.02 * f + 0.37 * static_cast<double>(id);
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

void BM_OpenTracks(benchmark::State& state) {
  double first_peak = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    if (!g_window->openTracks(QString::fromStdString(g_tracks_path))) {
      state.SkipWithError("openTracks failed");
    }
    QApplication::processEvents();
    if (first_peak == 0) first_peak = StatusMiB("VmHWM:");
  }
  ReportProcessCpu(state, cpu_start);
  state.counters["first_open_peak_mib"] = first_peak;
  state.counters["tracks"] = static_cast<double>(g_window->document()->tracks().size());
  ReportMemory(state);
}

// The later cases also run alone (--benchmark_filter): open the file first.
void EnsureTracksLoaded() {
  if (g_window->document()->tracks().size() == static_cast<size_t>(kTracks)) return;
  g_window->openTracks(QString::fromStdString(g_tracks_path));
  QApplication::processEvents();
}

void BM_StepFrame(benchmark::State& state) {
  EnsureTracksLoaded();
  Document* document = g_window->document();
  FrameIndex frame = 1000;
  document->setCurrentFrame(frame);
  QApplication::processEvents();
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    document->setCurrentFrame(++frame);
    QApplication::processEvents();
  }
  ReportProcessCpu(state, cpu_start);
  ReportMemory(state);
}

void BM_SelectTrack(benchmark::State& state) {
  EnsureTracksLoaded();
  Document* document = g_window->document();
  document->setCurrentFrame(1000);
  QApplication::processEvents();
  TrackId id = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    // Tracks alive at frame 1000, one after another.
    do {
      id = (id + 1) % kTracks;
    } while (!document->tracks().Find(id)->At(1000));
    document->setSelection({id});
    QApplication::processEvents();
  }
  ReportProcessCpu(state, cpu_start);
  ReportMemory(state);
}

BENCHMARK(BM_OpenTracks)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_StepFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_SelectTrack)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  using namespace swarmtrack;
  const StereoRig rig = MakeProtocolRig();
  g_tracks_path = (std::filesystem::temp_directory_path() /
                   ("swarmtrack_stress_10k_" + std::to_string(getpid()) + ".csv"))
                      .string();
  // Written by a child, so the generated set does not count in this process's peak.
  const pid_t child = fork();
  if (child == 0) {
    WriteTracksCsv(g_tracks_path, MakeTracks(rig));
    _exit(0);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    return 1;
  }
  VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackBench");
  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return 1;
  g_window = &window;
  window.document()->setRig(rig, "protocol");
  QTest::qWait(200);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::filesystem::remove(g_tracks_path);
  return 0;
}
