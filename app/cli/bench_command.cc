#include "app/cli/bench_command.h"

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/base/error.h"
#include "core/benchmark/benchmark_suite.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace swarmtrack::cli {
namespace {

BenchPlotter g_plotter = nullptr;
StopToken* g_interrupt = nullptr;

void OnInterrupt(int) {
  if (g_interrupt) g_interrupt->RequestStop();
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

// Plots when the build has a plotter; says why not otherwise.
void Plot(const std::vector<BenchmarkSummary>& summaries, const std::string& out_dir) {
  if (!g_plotter) {
    std::cout << "plots: not written; this build has no GUI (Qt Charts). Plot the summary with "
                 "a GUI build: swarmtrack bench --replot --out "
              << out_dir << "\n";
    return;
  }
  for (const std::string& path : g_plotter(summaries, out_dir)) {
    std::cout << "plot " << path << "\n";
  }
}

}  // namespace

void SetBenchPlotter(BenchPlotter plotter) { g_plotter = plotter; }

int RunBenchCommand(int argc, char** argv) {
  BenchmarkOptions options;
  std::string out_dir;
  std::string experiments = "density,velocity,smoothness,scale,length";
  std::string methods = "joint,rt,tr,trs";
  std::string kinetic = "nn,sm,imnn,imsm";
  std::string points;
  bool replot = false;
  bool in_process = false;
  ArgParser args("bench",
                 "Run the paper's experiments and ours on simulated swarms "
                 "(docs/benchmark-protocol.md): density, velocity, smoothness, scale, length. "
                 "Writes DIR/runs.csv (one row per run), DIR/summary.csv (means over seeds) and, "
                 "in a GUI build, DIR/bench-<experiment>.png.");
  args.Required("--out", &out_dir, "DIR", "output folder (created)");
  args.AddFlag("--quick", &options.quick,
               "reduced sweep: 3 points per experiment, 1 seed, 50 frames (a few minutes)");
  args.Add("--experiments", &experiments, "LIST", "comma-separated experiments to run");
  args.Add("--methods", &methods, "LIST", "comma-separated methods: joint, rt, tr, trs");
  args.Add("--kinetic", &kinetic, "LIST", "kinetic models of the joint method: nn, sm, imnn, imsm");
  args.Add("--seeds", &options.seeds, "N", "seeds per configuration (ignored by --quick: 1)");
  args.Add("--first-seed", &options.first_seed, "S", "seed of the first repetition");
  args.Add("--frames", &options.frames, "N",
           "frames per scenario instead of the protocol's (tests); 0 = protocol");
  args.Add("--points", &points, "LIST",
           "swept values replacing every selected experiment's (tests), e.g. 10,20");
  args.AddFlag("--in-process", &in_process,
               "run every run in this process (no child per run: peak memory is then the "
               "sweep's, not the run's)");
  args.AddFlag("--replot", &replot, "only redraw the plots from DIR/summary.csv");
  args.SetEpilog(
      "Each run is a forked child process, so peak memory (VmHWM over the reconstruction "
      "step) is that run's own. Ctrl-C stops the sweep and keeps the finished runs.");
  if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;

  if (replot) {
    Plot(ReadBenchmarkSummaryCsv((std::filesystem::path(out_dir) / "summary.csv").string()),
         out_dir);
    return kExitSuccess;
  }
  options.experiments = SplitList(experiments);
  options.methods = SplitList(methods);
  options.kinetic_models.clear();
  for (const std::string& name : SplitList(kinetic)) {
    const auto model = ParseKineticModel(name);
    if (!model) {
      std::cerr << "swarmtrack bench: unknown kinetic model '" << name
                << "' (expected nn, sm, imnn or imsm)\n";
      return kExitUsage;
    }
    options.kinetic_models.push_back(*model);
  }
  for (const std::string& item : SplitList(points)) {
    try {
      size_t used = 0;
      options.points.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      std::cerr << "swarmtrack bench: --points: '" << item << "' is not a number\n";
      return kExitUsage;
    }
  }
  options.isolate = !in_process;
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    for (const std::string& problem : problems)
      std::cerr << "swarmtrack bench: " << problem << "\n";
    return kExitUsage;
  }
  const std::vector<BenchmarkRun> plan = PlanBenchmark(options);
  std::filesystem::create_directories(out_dir);
  const std::string runs_path = (std::filesystem::path(out_dir) / "runs.csv").string();
  const std::string summary_path = (std::filesystem::path(out_dir) / "summary.csv").string();
  std::cout << "bench: " << plan.size() << " runs -> " << out_dir << std::endl;

  BenchmarkController controller(options, plan);
  StopToken stop;
  g_interrupt = &stop;
  const auto previous_handler = std::signal(SIGINT, OnInterrupt);
  controller.SetStopToken(stop);
  const auto start = std::chrono::steady_clock::now();
  controller.SetProgressCallback([&](const Progress& progress) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "[" << progress.done << "/" << progress.total << ", " << static_cast<int>(elapsed)
              << " s] " << progress.message << std::endl;
  });
  // Rewritten after every run, so an interrupted sweep keeps what finished.
  std::vector<BenchmarkRecord> finished;
  controller.SetRecordCallback([&](const BenchmarkRecord& record) {
    finished.push_back(record);
    WriteBenchmarkRunsCsv(runs_path, finished);
  });
  const RunStatus status = controller.Run();
  std::signal(SIGINT, previous_handler);
  g_interrupt = nullptr;

  const std::vector<BenchmarkRecord>& records = controller.records();
  WriteBenchmarkRunsCsv(runs_path, records);
  const std::vector<BenchmarkSummary> summaries = SummarizeBenchmark(records);
  WriteBenchmarkSummaryCsv(summary_path, summaries);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int failed = 0;
  for (const BenchmarkRecord& record : records) failed += record.status != RunStatus::kSuccess;
  std::cout << "bench: " << records.size() << " of " << plan.size() << " runs in "
            << static_cast<int>(seconds) << " s, " << failed << " failed\n"
            << "runs " << runs_path << "\nsummary " << summary_path << "\n";
  if (!summaries.empty()) Plot(summaries, out_dir);
  if (status == RunStatus::kCancelled) {
    std::cerr << "swarmtrack bench: stopped; the files hold the finished runs\n";
    return kExitFailure;
  }
  return failed == 0 ? kExitSuccess : kExitFailure;
}

}  // namespace swarmtrack::cli
