#include "core/benchmark/benchmark_suite.h"

#include "core/base/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/process_memory.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/reconstruction/baselines.h"
#include "core/reconstruction/stereo_detection_source.h"
#include "core/tracks/tracks_csv.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <poll.h>
#include <sstream>
#include <sys/types.h>
#include <sys/wait.h>
#include <tuple>
#include <unistd.h>

namespace swarmtrack {
namespace {

// The protocol's baseline gates were chosen at this speed (baselines.h).
constexpr double kBaselineReferenceSpeed = 0.02;

std::vector<double> Steps(double first, double last, double step) {
  std::vector<double> values;
  const int count = static_cast<int>(std::lround((last - first) / step)) + 1;
  for (int i = 0; i < count; ++i) values.push_back(first + i * step);
  return values;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string FormatValue(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string TemporaryTracksPath() {
  static std::atomic<int> counter{0};
  return (std::filesystem::temp_directory_path() /
          ("swarmtrack-bench-" + std::to_string(getpid()) + "-" +
           std::to_string(counter.fetch_add(1)) + ".csv"))
      .string();
}

// The pipeline's options for one run: the joint method with the run's
// kinetic model, or a baseline with its displacement gates scaled with the
// speed (baselines.h).
ReconstructionRunOptions RunOptions(const BenchmarkRun& run, const BenchmarkOptions& options) {
  ReconstructionRunOptions result;
  const std::optional<ReconstructionMethod> method = ParseReconstructionMethod(run.method);
  if (!method) throw Error(ErrorCode::kInvalidArgument, "unknown method '" + run.method + "'");
  result.method = *method;
  result.joint = options.reconstruction;
  if (run.kinetic_model) result.joint.kinetic_model = *run.kinetic_model;
  const double scale = run.scenario.speed / kBaselineReferenceSpeed;
  result.rt.tracker.max_displacement *= scale;
  result.tr.tracker.max_displacement *= scale;
  result.trs.search_radius_px *= scale;
  result.trs.stitch_gate *= scale;
  result.trs.stitch_gate_per_frame *= scale;
  return result;
}

// Reconstructs as `swarmtrack reconstruct` does: tracks stream to a file, so
// the memory figures do not grow with the output, and are read back to score.
TrackSet Reconstruct(const SimulationResult& simulation, const ReconstructionRunOptions& options,
                     const StopToken& stop, BenchmarkRecord* record) {
  const std::string path = TemporaryTracksPath();
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{path};
  ReconstructionStats stats;
  {
    std::ofstream out(path);
    if (!out) throw Error(ErrorCode::kIo, "cannot write " + path);
    TracksCsvWriter writer(out, path);
    DetectionSequenceSource source(simulation.left, simulation.right);
    record->status = ReconstructStream(
        simulation.rig, &source, options, [&writer](Track&& track) { writer.Write(track); },
        &stats, {}, stop);
    out.close();
    if (!out) throw Error(ErrorCode::kIo, "writing the temporary tracks file failed");
  }
  record->frames = stats.frames;
  record->seconds = stats.seconds;
  if (record->status == RunStatus::kCancelled) return TrackSet();
  return ReadTracksCsv(path);
}

nlohmann::json RecordToJson(const BenchmarkRecord& record) {
  const EvaluationResult& m = record.metrics;
  return {{"status", static_cast<int>(record.status)},
          {"error", record.error},
          {"frames", record.frames},
          {"seconds", record.seconds},
          {"frames_per_second", record.frames_per_second},
          {"peak_memory_mib", record.peak_memory_mib},
          {"reconstruction_memory_mib", record.reconstruction_memory_mib},
          {"truth_tracks", m.truth_tracks},
          {"tracks", m.tracks},
          {"correct_tracks", m.correct_tracks},
          {"complete_tracks", m.complete_tracks},
          {"ct", m.ct},
          {"cp", m.cp},
          {"pr", m.pr},
          {"mota", m.mota},
          {"motp", m.motp},
          {"idf1", m.idf1},
          {"id_switches", m.id_switches},
          {"fragmentations", m.fragmentations}};
}

void RecordFromJson(const nlohmann::json& json, BenchmarkRecord* record) {
  EvaluationResult& m = record->metrics;
  record->status = static_cast<RunStatus>(json.at("status").get<int>());
  record->error = json.at("error").get<std::string>();
  record->frames = json.at("frames").get<int64_t>();
  record->seconds = json.at("seconds").get<double>();
  record->frames_per_second = json.at("frames_per_second").get<double>();
  record->peak_memory_mib = json.at("peak_memory_mib").get<double>();
  record->reconstruction_memory_mib = json.at("reconstruction_memory_mib").get<double>();
  m.truth_tracks = json.at("truth_tracks").get<int64_t>();
  m.tracks = json.at("tracks").get<int64_t>();
  m.correct_tracks = json.at("correct_tracks").get<int64_t>();
  m.complete_tracks = json.at("complete_tracks").get<int64_t>();
  m.ct = json.at("ct").get<double>();
  m.cp = json.at("cp").get<double>();
  m.pr = json.at("pr").get<double>();
  m.mota = json.at("mota").get<double>();
  m.motp = json.at("motp").get<double>();
  m.idf1 = json.at("idf1").get<double>();
  m.id_switches = json.at("id_switches").get<int64_t>();
  m.fragmentations = json.at("fragmentations").get<int64_t>();
}

void WriteAll(int fd, const std::string& text) {
  size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    written += static_cast<size_t>(n);
  }
}

}  // namespace

const std::vector<std::string>& BenchmarkExperimentNames() {
  static const std::vector<std::string> names = {"density", "velocity", "smoothness", "scale",
                                                 "length"};
  return names;
}

const std::vector<std::string>& BenchmarkMethodNames() {
  static const std::vector<std::string> names = {"joint", "rt", "tr", "trs"};
  return names;
}

std::vector<std::string> BenchmarkOptions::Validate() const {
  std::vector<std::string> problems;
  if (experiments.empty()) problems.push_back("no experiment selected");
  for (const std::string& name : experiments) {
    if (!Contains(BenchmarkExperimentNames(), name)) {
      problems.push_back("unknown experiment '" + name +
                         "' (expected density, velocity, smoothness, scale or length)");
    }
  }
  if (methods.empty()) problems.push_back("no method selected");
  for (const std::string& name : methods) {
    if (!Contains(BenchmarkMethodNames(), name)) {
      problems.push_back("unknown method '" + name + "' (expected joint, rt, tr or trs)");
    }
  }
  if (Contains(methods, "joint") && kinetic_models.empty()) {
    problems.push_back("the joint method needs at least one kinetic model");
  }
  if (seeds < 1) problems.push_back("seeds must be at least 1, got " + std::to_string(seeds));
  if (frames < 0) problems.push_back("frames must be >= 0, got " + std::to_string(frames));
  for (const std::string& problem : reconstruction.Validate()) {
    problems.push_back("reconstruction: " + problem);
  }
  for (const std::string& problem : evaluation.Validate()) {
    problems.push_back("evaluation: " + problem);
  }
  return problems;
}

std::string BenchmarkRun::SeriesName() const {
  return kinetic_model ? method + "-" + KineticModelName(*kinetic_model) : method;
}

std::vector<BenchmarkRun> PlanBenchmark(const BenchmarkOptions& options) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    std::string message = "invalid benchmark options:";
    for (const std::string& problem : problems) message += " " + problem + ";";
    throw Error(ErrorCode::kInvalidArgument, message);
  }
  const bool quick = options.quick;
  const int seeds = quick ? 1 : options.seeds;
  const int frames = options.frames > 0 ? options.frames : (quick ? 50 : 100);
  const auto values = [&](std::vector<double> full, std::vector<double> reduced) {
    if (!options.points.empty()) return options.points;
    return quick ? reduced : full;
  };

  struct Sweep {
    std::string experiment, variant, parameter;
    std::vector<double> values;
    SimulationOptions base;
    bool all_kinetic_models = true;  // else the joint method runs with the default model only
    bool baselines = true;
  };
  std::vector<Sweep> sweeps;
  for (const std::string& experiment : options.experiments) {
    SimulationOptions base;
    base.frames = frames;
    base.smoothness = 0.7;
    if (experiment == "density") {
      base.speed = 0.02;
      sweeps.push_back(
          {experiment, "", "objects", values(Steps(20, 150, 10), {20, 80, 150}), base});
    } else if (experiment == "velocity") {
      base.num_objects = 70;
      sweeps.push_back(
          {experiment, "", "speed", values(Steps(0.010, 0.050, 0.005), {0.01, 0.03, 0.05}), base});
    } else if (experiment == "smoothness") {
      base.num_objects = 50;
      for (double speed : {0.01, 0.04}) {
        base.speed = speed;
        sweeps.push_back({experiment, "v=" + FormatValue(speed), "smoothness",
                          values(Steps(0.1, 1.0, 0.1), {0.1, 0.5, 1.0}), base});
      }
    } else if (experiment == "scale") {
      base.speed = 0.02;
      sweeps.push_back({experiment, "", "objects", values({200, 300, 500, 1000}, {200, 500}), base,
                        false, true});
    } else if (experiment == "length") {
      base.num_objects = 150;
      base.speed = 0.02;
      std::vector<double> lengths =
          quick ? std::vector<double>{300, 1000} : std::vector<double>{1000, 3000, 10000};
      if (options.frames > 0) lengths = {1.0 * frames, 2.0 * frames, 4.0 * frames};
      if (!options.points.empty()) lengths = options.points;
      sweeps.push_back({experiment, "", "frames", lengths, base, false, false});
    }
  }

  std::vector<BenchmarkRun> plan;
  for (const Sweep& sweep : sweeps) {
    for (double value : sweep.values) {
      SimulationOptions scenario = sweep.base;
      if (sweep.parameter == "objects") scenario.num_objects = static_cast<int>(value);
      if (sweep.parameter == "speed") scenario.speed = value;
      if (sweep.parameter == "smoothness") scenario.smoothness = value;
      if (sweep.parameter == "frames") scenario.frames = static_cast<int>(value);
      std::vector<std::pair<std::string, std::optional<KineticModel>>> series;
      for (const std::string& method : options.methods) {
        if (method == "joint") {
          if (sweep.all_kinetic_models) {
            for (KineticModel model : options.kinetic_models) series.emplace_back(method, model);
          } else {
            series.emplace_back(method, options.reconstruction.kinetic_model);
          }
        } else if (sweep.baselines) {
          series.emplace_back(method, std::nullopt);
        }
      }
      for (const auto& [method, model] : series) {
        for (int s = 0; s < seeds; ++s) {
          BenchmarkRun run;
          run.experiment = sweep.experiment;
          run.variant = sweep.variant;
          run.method = method;
          run.kinetic_model = model;
          run.parameter = sweep.parameter;
          run.value = value;
          run.scenario = scenario;
          run.scenario.seed = options.first_seed + s;
          plan.push_back(run);
        }
      }
    }
  }
  return plan;
}

BenchmarkRecord RunBenchmarkRun(const BenchmarkRun& run, const BenchmarkOptions& options,
                                const StopToken& stop) {
  BenchmarkRecord record;
  record.run = run;
  try {
    const SimulationResult simulation = Simulate(run.scenario);
    const double resident_at_start = RestartPeakResidentMiB();
    const TrackSet tracks = Reconstruct(simulation, RunOptions(run, options), stop, &record);
    record.peak_memory_mib = PeakResidentMiB();
    record.reconstruction_memory_mib = std::max(0.0, record.peak_memory_mib - resident_at_start);
    record.frames_per_second = record.frames / std::max(record.seconds, 1e-9);
    if (record.status == RunStatus::kSuccess) {
      record.metrics = Evaluate(simulation.truth, tracks, options.evaluation);
    }
  } catch (const Error& error) {
    record.status =
        error.code() == ErrorCode::kCancelled ? RunStatus::kCancelled : RunStatus::kFailed;
    record.error = error.what();
  } catch (const std::exception& error) {
    record.status = RunStatus::kFailed;
    record.error = error.what();
  }
  return record;
}

BenchmarkController::BenchmarkController(BenchmarkOptions options, std::vector<BenchmarkRun> plan)
    : options_(std::move(options)), plan_(std::move(plan)) {}

RunStatus BenchmarkController::Run() {
  records_.clear();
  const int64_t total = static_cast<int64_t>(plan_.size());
  for (int64_t i = 0; i < total; ++i) {
    if (stop_.StopRequested()) return RunStatus::kCancelled;
    const BenchmarkRun& run = plan_[i];
    BenchmarkRecord record =
        options_.isolate ? RunIsolated(run) : RunBenchmarkRun(run, options_, stop_);
    if (record.status == RunStatus::kCancelled) return RunStatus::kCancelled;
    records_.push_back(record);
    if (on_record_) on_record_(records_.back());
    if (progress_) {
      std::ostringstream message;
      message << run.experiment << (run.variant.empty() ? "" : " " + run.variant) << " "
              << run.parameter << "=" << run.value << " " << run.SeriesName() << " seed "
              << run.scenario.seed << ": ";
      if (record.status == RunStatus::kSuccess) {
        message << "CT " << record.metrics.ct << " CP " << record.metrics.cp << " PR "
                << record.metrics.pr << ", " << record.frames_per_second << " frames/s";
      } else {
        message << "failed: " << record.error;
      }
      progress_({"bench", i + 1, total, message.str()});
    }
  }
  return RunStatus::kSuccess;
}

BenchmarkRecord BenchmarkController::RunIsolated(const BenchmarkRun& run) {
  BenchmarkRecord record;
  record.run = run;
  int fds[2];
  if (pipe(fds) != 0) {
    record.error = "pipe() failed";
    return record;
  }
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    record.error = "fork() failed";
    return record;
  }
  if (child == 0) {
    // The child: one run, its record as JSON on the pipe, then leave without
    // running the parent's exit handlers.
    close(fds[0]);
    const BenchmarkRecord result = RunBenchmarkRun(run, options_);
    WriteAll(fds[1], RecordToJson(result).dump());
    close(fds[1]);
    std::_Exit(0);
  }
  close(fds[1]);
  std::string text;
  bool stopped = false;
  char buffer[4096];
  while (true) {
    if (stop_.StopRequested()) {
      kill(child, SIGKILL);
      stopped = true;
      break;
    }
    pollfd poll_fd{fds[0], POLLIN, 0};
    const int ready = poll(&poll_fd, 1, 200);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = read(fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
  }
  close(fds[0]);
  int wait_status = 0;
  while (waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (stopped || stop_.StopRequested()) {
    record.status = RunStatus::kCancelled;
    record.error = "stopped";
    return record;
  }
  if (WIFSIGNALED(wait_status)) {
    record.status = RunStatus::kFailed;
    record.error = "the run's process ended by signal " + std::to_string(WTERMSIG(wait_status)) +
                   (WTERMSIG(wait_status) == SIGKILL ? " (out of memory?)" : "");
    return record;
  }
  try {
    RecordFromJson(nlohmann::json::parse(text), &record);
  } catch (const std::exception& error) {
    record.status = RunStatus::kFailed;
    record.error = std::string("the run's process sent no result: ") + error.what();
  }
  return record;
}

std::vector<BenchmarkSummary> SummarizeBenchmark(const std::vector<BenchmarkRecord>& records) {
  std::vector<BenchmarkSummary> summaries;
  std::map<std::tuple<std::string, std::string, std::string, double>, size_t> index;
  for (const BenchmarkRecord& record : records) {
    const BenchmarkRun& run = record.run;
    const auto key = std::make_tuple(run.experiment, run.variant, run.SeriesName(), run.value);
    auto found = index.find(key);
    if (found == index.end()) {
      BenchmarkSummary summary;
      summary.experiment = run.experiment;
      summary.variant = run.variant;
      summary.series = run.SeriesName();
      summary.parameter = run.parameter;
      summary.value = run.value;
      found = index.emplace(key, summaries.size()).first;
      summaries.push_back(summary);
    }
    BenchmarkSummary& summary = summaries[found->second];
    if (record.status != RunStatus::kSuccess) {
      ++summary.failed;
      continue;
    }
    ++summary.runs;
    summary.ct += record.metrics.ct;
    summary.cp += record.metrics.cp;
    summary.pr += record.metrics.pr;
    summary.mota += record.metrics.mota;
    summary.idf1 += record.metrics.idf1;
    summary.frames_per_second += record.frames_per_second;
    summary.peak_memory_mib += record.peak_memory_mib;
    summary.reconstruction_memory_mib += record.reconstruction_memory_mib;
  }
  for (BenchmarkSummary& summary : summaries) {
    if (summary.runs == 0) continue;
    const double n = summary.runs;
    for (double* value : {&summary.ct, &summary.cp, &summary.pr, &summary.mota, &summary.idf1,
                          &summary.frames_per_second, &summary.peak_memory_mib,
                          &summary.reconstruction_memory_mib}) {
      *value /= n;
    }
  }
  return summaries;
}

const std::vector<std::string>& BenchmarkRunsColumns() {
  static const std::vector<std::string> columns = {"experiment",
                                                   "variant",
                                                   "method",
                                                   "kinetic_model",
                                                   "series",
                                                   "parameter",
                                                   "value",
                                                   "objects",
                                                   "speed",
                                                   "smoothness",
                                                   "frames",
                                                   "seed",
                                                   "status",
                                                   "ct",
                                                   "cp",
                                                   "pr",
                                                   "mota",
                                                   "motp",
                                                   "idf1",
                                                   "id_switches",
                                                   "fragmentations",
                                                   "truth_tracks",
                                                   "tracks",
                                                   "complete_tracks",
                                                   "seconds",
                                                   "frames_per_second",
                                                   "peak_memory_mib",
                                                   "reconstruction_memory_mib",
                                                   "error"};
  return columns;
}

const std::vector<std::string>& BenchmarkSummaryColumns() {
  static const std::vector<std::string> columns = {"experiment",
                                                   "variant",
                                                   "series",
                                                   "parameter",
                                                   "value",
                                                   "runs",
                                                   "failed",
                                                   "ct",
                                                   "cp",
                                                   "pr",
                                                   "mota",
                                                   "idf1",
                                                   "frames_per_second",
                                                   "peak_memory_mib",
                                                   "reconstruction_memory_mib"};
  return columns;
}

void WriteBenchmarkRunsCsv(const std::string& path, const std::vector<BenchmarkRecord>& records) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    CsvWriter csv(out);
    for (const std::string& column : BenchmarkRunsColumns()) csv.Field(column);
    csv.EndRow();
    for (const BenchmarkRecord& record : records) {
      const BenchmarkRun& run = record.run;
      const EvaluationResult& m = record.metrics;
      csv.Field(run.experiment).Field(run.variant).Field(run.method);
      csv.Field(run.kinetic_model ? KineticModelName(*run.kinetic_model) : "");
      csv.Field(run.SeriesName()).Field(run.parameter).Field(run.value);
      csv.Field(run.scenario.num_objects).Field(run.scenario.speed);
      csv.Field(run.scenario.smoothness).Field(run.scenario.frames).Field(run.scenario.seed);
      csv.Field(RunStatusName(record.status));
      csv.Field(m.ct).Field(m.cp).Field(m.pr).Field(m.mota).Field(m.motp).Field(m.idf1);
      csv.Field(m.id_switches).Field(m.fragmentations).Field(m.truth_tracks).Field(m.tracks);
      csv.Field(m.complete_tracks).Field(record.seconds).Field(record.frames_per_second);
      csv.Field(record.peak_memory_mib).Field(record.reconstruction_memory_mib);
      csv.Field(record.error);
      csv.EndRow();
    }
  });
}

void WriteBenchmarkSummaryCsv(const std::string& path,
                              const std::vector<BenchmarkSummary>& summaries) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    CsvWriter csv(out);
    for (const std::string& column : BenchmarkSummaryColumns()) csv.Field(column);
    csv.EndRow();
    for (const BenchmarkSummary& s : summaries) {
      csv.Field(s.experiment).Field(s.variant).Field(s.series).Field(s.parameter).Field(s.value);
      csv.Field(s.runs).Field(s.failed);
      csv.Field(s.ct).Field(s.cp).Field(s.pr).Field(s.mota).Field(s.idf1);
      csv.Field(s.frames_per_second).Field(s.peak_memory_mib).Field(s.reconstruction_memory_mib);
      csv.EndRow();
    }
  });
}

std::vector<BenchmarkSummary> ReadBenchmarkSummaryCsv(const std::string& path) {
  CsvReader csv(path);
  std::vector<int> column;
  for (const std::string& name : BenchmarkSummaryColumns()) {
    column.push_back(csv.RequireColumn(name));
  }
  std::vector<BenchmarkSummary> summaries;
  while (csv.Next()) {
    BenchmarkSummary s;
    int c = 0;
    s.experiment = std::string(csv.GetString(column[c++]));
    s.variant = std::string(csv.GetString(column[c++]));
    s.series = std::string(csv.GetString(column[c++]));
    s.parameter = std::string(csv.GetString(column[c++]));
    s.value = csv.GetDouble(column[c++]);
    s.runs = static_cast<int>(csv.GetInt(column[c++]));
    s.failed = static_cast<int>(csv.GetInt(column[c++]));
    for (double* value : {&s.ct, &s.cp, &s.pr, &s.mota, &s.idf1, &s.frames_per_second,
                          &s.peak_memory_mib, &s.reconstruction_memory_mib}) {
      *value = csv.GetDouble(column[c++]);
    }
    summaries.push_back(s);
  }
  return summaries;
}

}  // namespace swarmtrack
