#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace swarmtrack {
namespace {

constexpr double kTolerance = 1e-9;

// Every feasible assignment, by depth-first enumeration (small problems only).
struct BruteForce {
  std::vector<double> costs;  // sorted
  std::vector<std::vector<int>> solutions;
};

void Enumerate(const AssignmentProblem& p, int row, double cost, std::vector<int>* current,
               std::vector<char>* used, BruteForce* out) {
  if (row == p.num_rows()) {
    out->costs.push_back(cost);
    out->solutions.push_back(*current);
    return;
  }
  if (p.has_miss(row)) {
    (*current)[row] = -1;
    Enumerate(p, row + 1, cost + p.miss_cost(row), current, used, out);
  }
  for (int index = p.row_begin(row); index < p.row_end(row); ++index) {
    const int col = p.candidate_col(index);
    if ((*used)[col]) continue;
    (*used)[col] = 1;
    (*current)[row] = col;
    Enumerate(p, row + 1, cost + p.candidate_cost(index), current, used, out);
    (*used)[col] = 0;
  }
}

BruteForce SolveByBruteForce(const AssignmentProblem& p) {
  BruteForce out;
  std::vector<int> current(p.num_rows(), -1);
  std::vector<char> used(p.num_cols(), 0);
  Enumerate(p, 0, 0.0, &current, &used, &out);
  std::sort(out.costs.begin(), out.costs.end());
  return out;
}

struct RandomSpec {
  int max_rows = 5;
  int max_cols = 5;
};

// Random problems covering square and rectangular shapes, sparse and dense,
// integer costs (ties), negative costs, and rows with and without misses.
AssignmentProblem RandomProblem(std::mt19937* rng, const RandomSpec& spec = {}) {
  std::uniform_int_distribution<int> rows_dist(0, spec.max_rows);
  std::uniform_int_distribution<int> cols_dist(0, spec.max_cols);
  const int rows = rows_dist(*rng);
  const int cols = cols_dist(*rng);
  const double density = std::uniform_real_distribution<double>(0.2, 1.0)(*rng);
  const int cost_kind = std::uniform_int_distribution<int>(0, 2)(*rng);
  const int miss_kind = std::uniform_int_distribution<int>(0, 2)(*rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto draw_cost = [&]() {
    switch (cost_kind) {
      case 0:
        return static_cast<double>(std::uniform_int_distribution<int>(0, 3)(*rng));
      case 1:
        return std::round(unit(*rng) * 1000.0) / 8.0 - 40.0;
      default:
        return unit(*rng) * 10.0 - 2.0;
    }
  };
  AssignmentProblem p(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (unit(*rng) < density) p.AddCandidate(r, c, draw_cost());
    }
    if (miss_kind == 1 || (miss_kind == 2 && unit(*rng) < 0.5)) p.SetMissCost(r, draw_cost());
  }
  p.Finalize();
  return p;
}

std::vector<double> Costs(const std::vector<Assignment>& list) {
  std::vector<double> costs;
  for (const Assignment& a : list) costs.push_back(a.cost);
  return costs;
}

// Checks a ranked list against brute force's sorted costs (a prefix of
// length min(k, all)). Returns the number of failures to stop early.
void ExpectRanking(const AssignmentProblem& p, const BruteForce& brute, int k,
                   const std::vector<Assignment>& ranked, const std::string& what) {
  const size_t expected = std::min<size_t>(k, brute.costs.size());
  ASSERT_EQ(ranked.size(), expected) << what << " k=" << k;
  std::set<std::vector<int>> distinct;
  for (size_t i = 0; i < ranked.size(); ++i) {
    ASSERT_NEAR(ranked[i].cost, brute.costs[i], kTolerance) << what << " k=" << k << " i=" << i;
    const std::optional<double> recomputed = EvaluateAssignment(p, ranked[i].row_to_col);
    ASSERT_TRUE(recomputed.has_value()) << what << " infeasible solution at " << i;
    ASSERT_NEAR(*recomputed, ranked[i].cost, kTolerance) << what;
    if (i > 0) {
      ASSERT_LE(ranked[i - 1].cost, ranked[i].cost + kTolerance) << what;
    }
    ASSERT_TRUE(distinct.insert(ranked[i].row_to_col).second) << what << " duplicate at " << i;
  }
}

TEST(AssignmentProblemTest, FinalizeSortsAndKeepsLowestDuplicate) {
  AssignmentProblem p(2, 3);
  p.AddCandidate(1, 2, 5.0);
  p.AddCandidate(0, 1, 1.0);
  p.AddCandidate(1, 0, 2.0);
  p.AddCandidate(1, 2, 3.0);
  EXPECT_FALSE(p.finalized());
  p.Finalize();
  ASSERT_EQ(p.num_candidates(), 3);
  EXPECT_EQ(p.row_begin(0), 0);
  EXPECT_EQ(p.row_end(0), 1);
  EXPECT_EQ(p.candidate_col(0), 1);
  EXPECT_EQ(p.candidate_col(1), 0);
  EXPECT_EQ(p.candidate_col(2), 2);
  EXPECT_DOUBLE_EQ(p.candidate_cost(2), 3.0);
  EXPECT_FALSE(p.has_miss(0));
}

TEST(AssignmentProblemTest, RejectsBadInput) {
  AssignmentProblem p(2, 2);
  EXPECT_THROW(p.AddCandidate(2, 0, 1.0), Error);
  EXPECT_THROW(p.AddCandidate(0, -1, 1.0), Error);
  EXPECT_THROW(p.AddCandidate(0, 0, std::nan("")), Error);
  EXPECT_THROW(p.AddCandidate(0, 0, AssignmentProblem::kInfinity), Error);
  EXPECT_THROW(p.SetMissCost(0, -AssignmentProblem::kInfinity), Error);
  EXPECT_THROW(p.SetMissCost(0, std::nan("")), Error);
  EXPECT_THROW(p.SetMissCost(5, 1.0), Error);
  EXPECT_THROW(AssignmentProblem(-1, 2), Error);
  p.AddCandidate(0, 0, 1.0);
  EXPECT_THROW(p.num_candidates(), Error);  // not finalized
  EXPECT_THROW(RankAssignments(p, -1), Error);
  RankOptions options;
  options.max_cost = std::nan("");
  EXPECT_FALSE(options.Validate().empty());
  EXPECT_THROW(RankAssignments(p, 1, options), Error);
}

TEST(AssignmentTest, HandWorkedRectangularCase) {
  // Rows r=0, a=1; columns x=0, y=1, z=2. Best: r->x, a->y (0). The second
  // best, r->z with a->x (5), changes two things at once relative to the
  // parent without r: one augmenting path from r alone would give 10. The
  // freed column x carries a negative dual that must be repaired first.
  AssignmentProblem p(2, 3);
  p.AddCandidate(0, 0, 0.0);
  p.AddCandidate(0, 1, 20.0);
  p.AddCandidate(0, 2, 15.0);
  p.AddCandidate(1, 0, -10.0);
  p.AddCandidate(1, 1, 0.0);
  p.AddCandidate(1, 2, 100.0);
  for (bool inherit : {false, true}) {
    RankOptions options;
    options.inherit_duals = inherit;
    const std::vector<Assignment> ranked = RankAssignments(p, 10, options);
    EXPECT_EQ(Costs(ranked), (std::vector<double>{0, 5, 10, 15, 100, 120}));
    ASSERT_GE(ranked.size(), 2u);
    EXPECT_EQ(ranked[0].row_to_col, (std::vector<int>{0, 1}));
    EXPECT_EQ(ranked[1].row_to_col, (std::vector<int>{2, 0}));
  }
}

TEST(AssignmentTest, InfeasibleAndTrivialProblems) {
  AssignmentProblem two_rows_one_col(2, 1);
  two_rows_one_col.AddCandidate(0, 0, 1.0);
  two_rows_one_col.AddCandidate(1, 0, 2.0);
  EXPECT_FALSE(SolveAssignment(two_rows_one_col).has_value());
  EXPECT_TRUE(RankAssignments(two_rows_one_col, 5).empty());
  two_rows_one_col.SetMissCost(1, 7.0);
  const std::optional<Assignment> best = SolveAssignment(two_rows_one_col);
  ASSERT_TRUE(best.has_value());
  EXPECT_DOUBLE_EQ(best->cost, 8.0);
  EXPECT_EQ(best->row_to_col, (std::vector<int>{0, -1}));

  AssignmentProblem no_candidates(1, 3);
  EXPECT_FALSE(SolveAssignment(no_candidates).has_value());

  AssignmentProblem empty(0, 4);
  const std::vector<Assignment> only = RankAssignments(empty, 3);
  ASSERT_EQ(only.size(), 1u);
  EXPECT_DOUBLE_EQ(only[0].cost, 0.0);
}

TEST(AssignmentTest, UnfinalizedProblemIsAccepted) {
  AssignmentProblem p(2, 2);
  p.AddCandidate(1, 1, 1.0);
  p.AddCandidate(1, 0, 5.0);
  p.AddCandidate(0, 1, 2.0);
  p.AddCandidate(0, 0, 4.0);
  const std::vector<Assignment> ranked = RankAssignments(p, 5);
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_DOUBLE_EQ(ranked[0].cost, 5.0);
  EXPECT_DOUBLE_EQ(ranked[1].cost, 7.0);
}

TEST(AssignmentTest, OptimumMatchesBruteForce) {
  std::mt19937 rng(12345);
  AssignmentSolver solver;
  int feasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const AssignmentProblem p = RandomProblem(&rng, {6, 6});
    const BruteForce brute = SolveByBruteForce(p);
    const std::optional<Assignment> best = solver.Solve(p);
    ASSERT_EQ(best.has_value(), !brute.costs.empty()) << "trial " << trial;
    if (!best) continue;
    ++feasible;
    EXPECT_NEAR(best->cost, brute.costs.front(), kTolerance) << "trial " << trial;
    const std::optional<double> recomputed = EvaluateAssignment(p, best->row_to_col);
    ASSERT_TRUE(recomputed.has_value());
    EXPECT_NEAR(*recomputed, best->cost, kTolerance);
  }
  // The generator must exercise both outcomes.
  EXPECT_GT(feasible, 1000);
  EXPECT_LT(feasible, 3000);
}

TEST(AssignmentTest, RankingMatchesBruteForceForEveryK) {
  std::mt19937 rng(777);
  AssignmentSolver solver;
  int checked_lists = 0;
  int every_k = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const AssignmentProblem p = RandomProblem(&rng);
    const BruteForce brute = SolveByBruteForce(p);
    const int total = static_cast<int>(brute.costs.size());
    // All of them (and asking for more returns exactly all).
    ExpectRanking(p, brute, total + 3, solver.Rank(p, total + 3), "all");
    // Every K up to the number of solutions when there are at most 120;
    // beyond that (up to ~1500 solutions) K = 1..10 and 10 random K.
    std::vector<int> ks;
    if (total <= 120) {
      for (int k = 1; k <= total; ++k) ks.push_back(k);
      ++every_k;
    } else {
      for (int k = 1; k <= 10; ++k) ks.push_back(k);
      for (int i = 0; i < 10; ++i) {
        ks.push_back(std::uniform_int_distribution<int>(11, total)(rng));
      }
    }
    for (int k : ks) {
      ExpectRanking(p, brute, k, solver.Rank(p, k), "trial " + std::to_string(trial));
      ++checked_lists;
      if (HasFatalFailure()) return;
    }
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(checked_lists, 5000);
  EXPECT_GT(every_k, 1000);
}

TEST(AssignmentTest, EveryOptionCombinationGivesTheSameCosts) {
  std::mt19937 rng(4242);
  AssignmentSolver solver;
  for (int trial = 0; trial < 300; ++trial) {
    const AssignmentProblem p = RandomProblem(&rng);
    const BruteForce brute = SolveByBruteForce(p);
    const int total = static_cast<int>(brute.costs.size());
    const int k = std::uniform_int_distribution<int>(1, std::max(1, total))(rng);
    for (int mask = 0; mask < 16; ++mask) {
      RankOptions options;
      options.use_components = mask & 1;
      options.inherit_duals = mask & 2;
      options.bounded_queue = mask & 4;
      options.slack_order = mask & 8;
      const std::string what = "trial " + std::to_string(trial) + " mask " + std::to_string(mask);
      ExpectRanking(p, brute, k, solver.Rank(p, k, options), what);
      ExpectRanking(p, brute, total + 1, solver.Rank(p, total + 1, options), what + " all");
      if (HasFatalFailure()) return;
    }
  }
}

TEST(AssignmentTest, CostCapKeepsOnlyCheaperSolutions) {
  std::mt19937 rng(99);
  AssignmentSolver solver;
  int capped = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const AssignmentProblem p = RandomProblem(&rng);
    const BruteForce brute = SolveByBruteForce(p);
    if (brute.costs.empty()) continue;
    const double cap =
        brute.costs[std::uniform_int_distribution<size_t>(0, brute.costs.size() - 1)(rng)];
    const int k = std::uniform_int_distribution<int>(1, 30)(rng);
    BruteForce below;
    for (double cost : brute.costs) {
      if (cost <= cap + kTolerance * std::max(1.0, std::abs(cap))) below.costs.push_back(cost);
    }
    for (int mask = 0; mask < 2; ++mask) {
      RankOptions options;
      options.use_components = mask == 1;
      options.max_cost = cap;
      ExpectRanking(p, below, k, solver.Rank(p, k, options), "trial " + std::to_string(trial));
      if (HasFatalFailure()) return;
    }
    capped += below.costs.size() < brute.costs.size();
  }
  EXPECT_GT(capped, 100);
}

// Larger sparse problems with several components, beyond brute force: all
// option combinations must agree, and the lists must be valid rankings.
TEST(AssignmentTest, ComponentsAgreeOnLargerSparseProblems) {
  std::mt19937 rng(2024);
  AssignmentSolver solver;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    const int rows = 24;
    const int cols = 20;
    AssignmentProblem p(rows, cols);
    for (int r = 0; r < rows; ++r) {
      const int group = r / 4;  // about 6 components of 4 rows
      for (int c = group * 3; c < std::min(cols, group * 3 + 4); ++c) {
        if (unit(rng) < 0.7) p.AddCandidate(r, c, std::floor(unit(rng) * 6.0));
      }
      p.SetMissCost(r, 3.0 + std::floor(unit(rng) * 3.0));
    }
    p.Finalize();
    const int k = 60;
    std::vector<double> reference;
    for (int mask = 0; mask < 16; ++mask) {
      RankOptions options;
      options.use_components = mask & 1;
      options.inherit_duals = mask & 2;
      options.bounded_queue = mask & 4;
      options.slack_order = mask & 8;
      const std::vector<Assignment> ranked = solver.Rank(p, k, options);
      ASSERT_EQ(ranked.size(), static_cast<size_t>(k));
      std::set<std::vector<int>> distinct;
      for (size_t i = 0; i < ranked.size(); ++i) {
        ASSERT_TRUE(distinct.insert(ranked[i].row_to_col).second);
        const std::optional<double> recomputed = EvaluateAssignment(p, ranked[i].row_to_col);
        ASSERT_TRUE(recomputed.has_value());
        ASSERT_NEAR(*recomputed, ranked[i].cost, kTolerance);
        if (i > 0) {
          ASSERT_LE(ranked[i - 1].cost, ranked[i].cost + kTolerance);
        }
      }
      const std::vector<double> costs = Costs(ranked);
      if (mask == 0) {
        reference = costs;
        EXPECT_NEAR(costs.front(), SolveAssignment(p)->cost, kTolerance);
      } else {
        for (size_t i = 0; i < costs.size(); ++i) {
          ASSERT_NEAR(costs[i], reference[i], kTolerance) << "mask " << mask << " i " << i;
        }
      }
    }
  }
}

// Many small components and small K: the merge bounds each component's list
// by the K-th offset of single and double deviations. The whole-problem
// ranking (checked against brute force above) is the reference.
TEST(AssignmentTest, ManyComponentsMatchWholeProblem) {
  std::mt19937 rng(31337);
  AssignmentSolver solver;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int groups = std::uniform_int_distribution<int>(2, 10)(rng);
    const bool integer = trial % 2 == 0;
    auto draw = [&]() { return integer ? std::floor(unit(rng) * 4.0) : unit(rng) * 3.0; };
    AssignmentProblem p(2 * groups + 1, 2 * groups);
    for (int g = 0; g < groups; ++g) {
      for (int r = 2 * g; r < 2 * g + 2; ++r) {
        for (int c = 2 * g; c < 2 * g + 2; ++c) {
          if (unit(rng) < 0.75) p.AddCandidate(r, c, draw());
        }
        if (unit(rng) < 0.8) p.SetMissCost(r, draw());
      }
    }
    p.SetMissCost(2 * groups, 1.0);  // a row without candidates: a trivial component
    p.Finalize();
    RankOptions whole;
    whole.use_components = false;
    for (int k : {1, 2, 3, 5, 8, 13, 21, 34, 55}) {
      const std::vector<Assignment> expected = solver.Rank(p, k, whole);
      const std::vector<Assignment> ranked = solver.Rank(p, k);
      ASSERT_EQ(ranked.size(), expected.size()) << "trial " << trial << " k " << k;
      std::set<std::vector<int>> distinct;
      for (size_t i = 0; i < ranked.size(); ++i) {
        ASSERT_NEAR(ranked[i].cost, expected[i].cost, kTolerance) << "trial " << trial;
        const std::optional<double> recomputed = EvaluateAssignment(p, ranked[i].row_to_col);
        ASSERT_TRUE(recomputed.has_value());
        ASSERT_NEAR(*recomputed, ranked[i].cost, kTolerance);
        ASSERT_TRUE(distinct.insert(ranked[i].row_to_col).second);
      }
    }
  }
}

TEST(AssignmentTest, RankHypothesesMatchesBruteForce) {
  std::mt19937 rng(8080);
  AssignmentSolver solver;
  for (int trial = 0; trial < 300; ++trial) {
    const int count = std::uniform_int_distribution<int>(1, 5)(rng);
    std::vector<AssignmentProblem> problems;
    std::vector<const AssignmentProblem*> pointers;
    std::vector<double> priors;
    struct Entry {
      double total;
      int hypothesis;
    };
    std::vector<Entry> all;
    for (int h = 0; h < count; ++h) {
      problems.push_back(RandomProblem(&rng, {4, 4}));
      priors.push_back(std::floor(std::uniform_real_distribution<double>(-3.0, 6.0)(rng)));
    }
    for (int h = 0; h < count; ++h) {
      pointers.push_back(&problems[h]);
      for (double cost : SolveByBruteForce(problems[h]).costs) all.push_back({priors[h] + cost, h});
    }
    std::sort(all.begin(), all.end(), [](const Entry& a, const Entry& b) {
      return a.total != b.total ? a.total < b.total : a.hypothesis < b.hypothesis;
    });
    const int total = static_cast<int>(all.size());
    for (int k : {1, 2, 3, 7, 20, total, total + 2}) {
      if (k <= 0) continue;
      const std::vector<HypothesisAssignment> ranked = solver.RankHypotheses(pointers, priors, k);
      ASSERT_EQ(ranked.size(), static_cast<size_t>(std::min(k, total))) << "trial " << trial;
      std::set<std::pair<int, std::vector<int>>> distinct;
      for (size_t i = 0; i < ranked.size(); ++i) {
        const HypothesisAssignment& entry = ranked[i];
        ASSERT_NEAR(entry.total_cost, all[i].total, kTolerance) << "trial " << trial << " i " << i;
        ASSERT_EQ(entry.hypothesis, all[i].hypothesis) << "ties go to the lower hypothesis";
        const std::optional<double> cost =
            EvaluateAssignment(problems[entry.hypothesis], entry.assignment.row_to_col);
        ASSERT_TRUE(cost.has_value());
        ASSERT_NEAR(*cost + priors[entry.hypothesis], entry.total_cost, kTolerance);
        ASSERT_TRUE(distinct.insert({entry.hypothesis, entry.assignment.row_to_col}).second);
      }
    }
  }
  const AssignmentProblem p(1, 1);
  EXPECT_THROW(RankHypotheses({&p}, {}, 3), Error);
  EXPECT_THROW(RankHypotheses({&p}, {std::nan("")}, 3), Error);
  EXPECT_THROW(RankHypotheses({nullptr}, {0.0}, 3), Error);
  EXPECT_THROW(RankHypotheses({&p}, {0.0}, -1), Error);
  EXPECT_TRUE(RankHypotheses({&p}, {0.0}, 3).empty());  // row 0 has no option at all
}

TEST(AssignmentTest, DeterministicAcrossCallsAndSolvers) {
  std::mt19937 rng(5);
  AssignmentSolver reused;
  for (int trial = 0; trial < 100; ++trial) {
    const AssignmentProblem p = RandomProblem(&rng);
    const std::vector<Assignment> a = reused.Rank(p, 20);
    const std::vector<Assignment> b = RankAssignments(p, 20);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].row_to_col, b[i].row_to_col);
      EXPECT_EQ(a[i].cost, b[i].cost);
    }
  }
}

}  // namespace
}  // namespace swarmtrack
