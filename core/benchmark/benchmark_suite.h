#pragma once

#include "core/base/progress.h"
#include "core/evaluation/evaluation.h"
#include "core/reconstruction/reconstruction_options.h"
#include "core/simulation/simulator.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// The experiments of docs/benchmark-protocol.md: the paper's three (density,
// velocity, smoothness) and our two (scale, length).
const std::vector<std::string>& BenchmarkExperimentNames();
// "joint", "rt", "tr", "trs".
const std::vector<std::string>& BenchmarkMethodNames();

// What to run. The defaults are the protocol's full sweep.
struct BenchmarkOptions {
  // Experiments to run, in this order; names from BenchmarkExperimentNames().
  std::vector<std::string> experiments = BenchmarkExperimentNames();
  // Methods to run; names from BenchmarkMethodNames().
  std::vector<std::string> methods = BenchmarkMethodNames();
  // Kinetic models of the joint method, as the paper compares them.
  std::vector<KineticModel> kinetic_models = {
      KineticModel::kNearestNeighbor, KineticModel::kSmoothMotion,
      KineticModel::kImageNearestNeighbor, KineticModel::kImageSmoothMotion};
  // Seeds per configuration: first_seed, first_seed + 1, ...
  int seeds = 3;
  int64_t first_seed = 1;  // seed of the first repetition
  // Reduced sweep: about three points per experiment, 1 seed, 50 frames,
  // scale up to N = 500, length 300 and 1000 frames (a few minutes).
  bool quick = false;
  // > 0: every scenario gets this many frames (length experiment included:
  // then its lengths are 1x, 2x and 4x this), for tests.
  int frames = 0;
  // Non-empty: the swept values of every selected experiment are replaced by
  // these (objects, speed, smoothness or frames), for tests.
  std::vector<double> points;
  // Run each run in a forked child process, so its peak memory is its own
  // and a crash is recorded instead of ending the sweep (Linux/POSIX).
  bool isolate = true;
  // The joint method's options; kinetic_model is set per run.
  ReconstructionOptions reconstruction;
  // Scoring; kappa defaults to the protocol's 0.015 m.
  EvaluationOptions evaluation;

  std::vector<std::string> Validate() const;
};

// One configuration: scenario, method, seed.
struct BenchmarkRun {
  std::string experiment;  // "density", "velocity", "smoothness", "scale", "length"
  std::string variant;     // sub-curve of an experiment ("v=0.01"), or empty
  std::string method;      // "joint", "rt", "tr", "trs"
  std::optional<KineticModel> kinetic_model;  // joint only
  std::string parameter;       // the swept parameter: "objects", "speed", "smoothness", "frames"
  double value = 0;            // its value in this run
  SimulationOptions scenario;  // the simulated swarm, seed included

  // "joint-sm", "rt", ...: one curve of a plot.
  std::string SeriesName() const;
};

// What one run measured.
struct BenchmarkRecord {
  BenchmarkRun run;
  RunStatus status = RunStatus::kFailed;
  std::string error;         // why it failed, empty on success
  EvaluationResult metrics;  // scores against the simulated truth
  int64_t frames = 0;        // frames reconstructed
  double seconds = 0;        // wall time of the reconstruction alone
  double frames_per_second = 0;
  // VmHWM over the reconstruction step: the process's peak resident memory,
  // inputs (detections, truth) included, MiB. 0 when not measurable.
  double peak_memory_mib = 0;
  // That peak minus the resident memory when the step started: what the
  // reconstruction itself added, MiB.
  double reconstruction_memory_mib = 0;
};

// Every run of a sweep, in order: experiment, swept value, method (joint with
// each kinetic model, then baselines), seed. Throws Error(kInvalidArgument)
// with the Validate() problems.
std::vector<BenchmarkRun> PlanBenchmark(const BenchmarkOptions& options);

// Runs one configuration in this process: simulate, reconstruct, evaluate.
// Failures are recorded, not thrown. For the joint method, tracks stream to
// a temporary CSV as `swarmtrack reconstruct` writes them, so its memory does
// not grow with the output; the peak-memory figures come from /proc
// (clear_refs resets VmHWM when the step starts).
BenchmarkRecord RunBenchmarkRun(const BenchmarkRun& run, const BenchmarkOptions& options,
                                const StopToken& stop = StopToken());

// Runs a plan one run at a time (in a child process each when
// options.isolate). Progress: stage "bench", done/total runs, message naming
// the run just finished. The stop token is polled at least every 0.2 s; a
// running child is then killed. Returns the records of the finished runs.
class BenchmarkController {
 public:
  BenchmarkController(BenchmarkOptions options, std::vector<BenchmarkRun> plan);

  void SetProgressCallback(ProgressCallback callback) { progress_ = std::move(callback); }
  void SetStopToken(StopToken stop) { stop_ = std::move(stop); }
  // Called after every run, e.g. to append it to a file.
  void SetRecordCallback(std::function<void(const BenchmarkRecord&)> callback) {
    on_record_ = std::move(callback);
  }

  RunStatus Run();
  const std::vector<BenchmarkRecord>& records() const { return records_; }

 private:
  BenchmarkRecord RunIsolated(const BenchmarkRun& run);

  BenchmarkOptions options_;
  std::vector<BenchmarkRun> plan_;
  ProgressCallback progress_;
  StopToken stop_;
  std::function<void(const BenchmarkRecord&)> on_record_;
  std::vector<BenchmarkRecord> records_;
};

// Mean over seeds of one (experiment, variant, series, value).
struct BenchmarkSummary {
  std::string experiment, variant, series, parameter;
  double value = 0;
  int runs = 0;    // successful runs averaged
  int failed = 0;  // runs that failed or were cancelled
  double ct = 0, cp = 0, pr = 0, mota = 0, idf1 = 0;
  double frames_per_second = 0, peak_memory_mib = 0, reconstruction_memory_mib = 0;
};

// Groups in first-appearance order.
std::vector<BenchmarkSummary> SummarizeBenchmark(const std::vector<BenchmarkRecord>& records);

// The columns of runs.csv and summary.csv, in order.
const std::vector<std::string>& BenchmarkRunsColumns();
const std::vector<std::string>& BenchmarkSummaryColumns();
// Writes them atomically; throw Error(kIo) on failure.
void WriteBenchmarkRunsCsv(const std::string& path, const std::vector<BenchmarkRecord>& records);
void WriteBenchmarkSummaryCsv(const std::string& path,
                              const std::vector<BenchmarkSummary>& summaries);
// Reads a summary.csv back (for plotting an earlier sweep). Throws
// Error(kParse / kFileNotFound) naming the file, line and column.
std::vector<BenchmarkSummary> ReadBenchmarkSummaryCsv(const std::string& path);

}  // namespace swarmtrack
