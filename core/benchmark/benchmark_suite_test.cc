#include "core/benchmark/benchmark_suite.h"

#include "core/base/error.h"
#include "core/io/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace swarmtrack {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("benchmark_suite_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(BenchmarkSuite, FullPlanFollowsTheProtocol) {
  BenchmarkOptions options;
  options.experiments = {"density"};
  const std::vector<BenchmarkRun> density = PlanBenchmark(options);
  // 14 densities x (4 kinetic models + 3 baselines) x 3 seeds.
  ASSERT_EQ(density.size(), 14u * 7u * 3u);
  EXPECT_EQ(density.front().scenario.num_objects, 20);
  EXPECT_EQ(density.back().scenario.num_objects, 150);
  EXPECT_DOUBLE_EQ(density.front().scenario.speed, 0.02);
  EXPECT_DOUBLE_EQ(density.front().scenario.smoothness, 0.7);
  EXPECT_EQ(density.front().scenario.frames, 100);
  EXPECT_EQ(density.front().SeriesName(), "joint-nn");
  EXPECT_EQ(density[2].scenario.seed, 3);
  EXPECT_EQ(density.back().SeriesName(), "trs");

  options.experiments = {"velocity"};
  const std::vector<BenchmarkRun> velocity = PlanBenchmark(options);
  ASSERT_EQ(velocity.size(), 9u * 7u * 3u);
  EXPECT_NEAR(velocity.back().scenario.speed, 0.05, 1e-12);
  EXPECT_EQ(velocity.back().scenario.num_objects, 70);

  options.experiments = {"smoothness"};
  const std::vector<BenchmarkRun> smoothness = PlanBenchmark(options);
  ASSERT_EQ(smoothness.size(), 2u * 10u * 7u * 3u);
  EXPECT_EQ(smoothness.front().variant, "v=0.01");
  EXPECT_EQ(smoothness.back().variant, "v=0.04");
  EXPECT_NEAR(smoothness.back().scenario.smoothness, 1.0, 1e-12);

  // Scale: the joint method with its default model, and the baselines.
  options.experiments = {"scale"};
  const std::vector<BenchmarkRun> scale = PlanBenchmark(options);
  ASSERT_EQ(scale.size(), 4u * 4u * 3u);
  EXPECT_EQ(scale.back().scenario.num_objects, 1000);

  // Length: the joint method only, up to 10,000 frames.
  options.experiments = {"length"};
  const std::vector<BenchmarkRun> length = PlanBenchmark(options);
  ASSERT_EQ(length.size(), 3u * 3u);
  EXPECT_EQ(length.back().scenario.frames, 10000);
  EXPECT_EQ(length.back().scenario.num_objects, 150);
  EXPECT_EQ(length.back().method, "joint");
}

TEST(BenchmarkSuite, QuickPlanIsSmall) {
  BenchmarkOptions options;
  options.quick = true;
  const std::vector<BenchmarkRun> plan = PlanBenchmark(options);
  for (const BenchmarkRun& run : plan) {
    EXPECT_EQ(run.scenario.seed, 1);
    if (run.experiment != "length") {
      EXPECT_EQ(run.scenario.frames, 50);
    }
  }
  // density, velocity: 3 x 7; smoothness: 2 x 3 x 7; scale: 2 x 4; length: 2.
  EXPECT_EQ(plan.size(), 21u + 21u + 42u + 8u + 2u);
}

TEST(BenchmarkSuite, InvalidOptionsAreNamed) {
  BenchmarkOptions options;
  options.experiments = {"densty"};
  options.methods = {"joint", "xyz"};
  options.seeds = 0;
  const std::vector<std::string> problems = options.Validate();
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("densty"), std::string::npos);
  EXPECT_NE(problems[1].find("xyz"), std::string::npos);
  EXPECT_NE(problems[2].find("seeds"), std::string::npos);
  EXPECT_THROW(PlanBenchmark(options), Error);
}

BenchmarkOptions TinyOptions() {
  BenchmarkOptions options;
  options.experiments = {"density"};
  options.kinetic_models = {KineticModel::kSmoothMotion};
  options.seeds = 1;
  options.frames = 15;
  options.points = {8};
  return options;
}

TEST(BenchmarkSuite, TinyRunsScoreEveryMethodInAChildProcess) {
  BenchmarkOptions options = TinyOptions();
  const std::vector<BenchmarkRun> plan = PlanBenchmark(options);
  ASSERT_EQ(plan.size(), 4u);  // joint-sm, rt, tr, trs
  BenchmarkController controller(options, plan);
  int reports = 0;
  controller.SetProgressCallback([&](const Progress& progress) {
    ++reports;
    EXPECT_EQ(progress.total, 4);
  });
  ASSERT_EQ(controller.Run(), RunStatus::kSuccess);
  EXPECT_EQ(reports, 4);
  ASSERT_EQ(controller.records().size(), 4u);
  for (const BenchmarkRecord& record : controller.records()) {
    SCOPED_TRACE(record.run.SeriesName());
    EXPECT_EQ(record.status, RunStatus::kSuccess) << record.error;
    EXPECT_EQ(record.frames, 15);
    EXPECT_GT(record.frames_per_second, 0);
    EXPECT_GT(record.peak_memory_mib, 1);
    EXPECT_GE(record.metrics.truth_tracks, 8);
    EXPECT_GE(record.metrics.ct, 0);
    EXPECT_LE(record.metrics.ct, 1);
  }
  // Eight well-separated objects over 15 frames: ours gets them all right.
  const BenchmarkRecord& joint = controller.records().front();
  EXPECT_GT(joint.metrics.ct, 0.9);
  EXPECT_GT(joint.metrics.pr, 0.9);

  // The same runs in this process give the same scores.
  const BenchmarkRecord direct = RunBenchmarkRun(plan.front(), options);
  EXPECT_DOUBLE_EQ(direct.metrics.ct, joint.metrics.ct);
  EXPECT_DOUBLE_EQ(direct.metrics.cp, joint.metrics.cp);
  EXPECT_DOUBLE_EQ(direct.metrics.pr, joint.metrics.pr);
}

TEST(BenchmarkSuite, StopBeforeTheFirstRunCancels) {
  BenchmarkOptions options = TinyOptions();
  BenchmarkController controller(options, PlanBenchmark(options));
  StopToken stop;
  stop.RequestStop();
  controller.SetStopToken(stop);
  EXPECT_EQ(controller.Run(), RunStatus::kCancelled);
  EXPECT_TRUE(controller.records().empty());
}

TEST(BenchmarkSuite, CsvFilesHaveTheDocumentedColumnsAndSummaryRoundTrips) {
  BenchmarkOptions options = TinyOptions();
  options.methods = {"rt"};
  options.seeds = 2;
  options.isolate = false;
  BenchmarkController controller(options, PlanBenchmark(options));
  ASSERT_EQ(controller.Run(), RunStatus::kSuccess);
  const std::string runs_path = TempPath("runs.csv");
  const std::string summary_path = TempPath("summary.csv");
  WriteBenchmarkRunsCsv(runs_path, controller.records());
  const std::vector<BenchmarkSummary> summaries = SummarizeBenchmark(controller.records());
  ASSERT_EQ(summaries.size(), 1u);
  EXPECT_EQ(summaries[0].runs, 2);
  EXPECT_NEAR(summaries[0].ct,
              (controller.records()[0].metrics.ct + controller.records()[1].metrics.ct) / 2, 1e-12);
  WriteBenchmarkSummaryCsv(summary_path, summaries);

  CsvReader runs(runs_path);
  EXPECT_EQ(runs.header(), BenchmarkRunsColumns());
  int rows = 0;
  while (runs.Next()) {
    ++rows;
    EXPECT_EQ(runs.GetString(runs.RequireColumn("method")), "rt");
    EXPECT_EQ(runs.GetString(runs.RequireColumn("status")), "success");
    EXPECT_EQ(runs.GetInt(runs.RequireColumn("seed")), rows);
  }
  EXPECT_EQ(rows, 2);

  const std::vector<BenchmarkSummary> read = ReadBenchmarkSummaryCsv(summary_path);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].series, "rt");
  EXPECT_EQ(read[0].parameter, "objects");
  EXPECT_DOUBLE_EQ(read[0].value, 8);
  EXPECT_DOUBLE_EQ(read[0].ct, summaries[0].ct);
  EXPECT_DOUBLE_EQ(read[0].frames_per_second, summaries[0].frames_per_second);

  // A summary with a column missing names it.
  {
    std::ofstream broken(summary_path);
    broken << "experiment,variant,series\n";
  }
  try {
    ReadBenchmarkSummaryCsv(summary_path);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(error.what()).find("parameter"), std::string::npos) << error.what();
  }
  std::filesystem::remove(runs_path);
  std::filesystem::remove(summary_path);
}

}  // namespace
}  // namespace swarmtrack
