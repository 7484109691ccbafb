#include "core/assignment/assignment_problem.h"
#include "core/assignment/murty_ranker.h"
#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <string>
#include <utility>

namespace swarmtrack {
namespace {

constexpr double kInf = AssignmentProblem::kInfinity;
constexpr double kCapTolerance = 1e-9;  // relative

int FindRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

// Offsets are sums taken in different orders; a bound loosened by a few ulps
// never drops a combination that ties with it.
double Loosened(double bound) { return bound + 1e-12 * std::max(1.0, std::abs(bound)); }

// A pair (a, b) of the lazy merge: component entry a with merged entry b.
struct Frontier {
  double offset;
  int a;
  int b;
};

// Heap order; ties by (a, b) keep the merge deterministic.
struct FrontierAfter {
  bool operator()(const Frontier& x, const Frontier& y) const {
    if (x.offset != y.offset) return x.offset > y.offset;
    return x.a != y.a ? x.a > y.a : x.b > y.b;
  }
};

}  // namespace

struct AssignmentSolver::Impl {
  MurtyRanker ranker;
  std::vector<MurtyRanker> rankers;  // one per component
  AssignmentProblem finalized;       // copy used when the caller did not finalize

  // Components: union-find over rows [0, n) and columns [n, n + m).
  std::vector<int> parent;
  std::vector<int> component_of_root;
  std::vector<int> row_component;    // -1: the row has no candidates and misses
  std::vector<int> component_start;  // rows of component c: component_rows[start[c], start[c+1])
  std::vector<int> component_rows;
  std::vector<int> component_fill;
  std::vector<int> local_col;    // global column -> local column of the current component
  std::vector<int> global_cols;  // per component, local column -> global column (flat)
  std::vector<int> global_cols_start;
  std::vector<AssignmentProblem> subproblems;

  // Per component, its ranked solutions: costs and local row_to_col (flat).
  std::vector<std::vector<double>> solution_costs;
  std::vector<std::vector<int>> solutions;
  std::vector<std::vector<double>> solution_row_costs;

  // Lazy merge: the running list of the K best cost offsets, and for each
  // merge step which component entry (a) and previous entry (b) made it.
  std::vector<double> merged;
  std::vector<double> next_merged;
  std::vector<std::vector<int>> pick_a;
  std::vector<std::vector<int>> pick_b;
  std::vector<Frontier> frontier_heap;
  std::vector<double> second_offsets;
  std::vector<char> col_used;
  std::vector<double> deviation_offsets;
  std::vector<int> row_cols;
  std::vector<double> row_costs;

  const AssignmentProblem& Finalized(const AssignmentProblem& problem) {
    if (problem.finalized()) return problem;
    finalized = problem;
    finalized.Finalize();
    return finalized;
  }

  std::vector<Assignment> RankWhole(const AssignmentProblem& problem, int k,
                                    const RankOptions& options);
  std::vector<Assignment> RankByComponents(const AssignmentProblem& problem, int k,
                                           const RankOptions& options);
  // Extends component c's list to hold entry `index`; false if it cannot.
  bool Extend(int c, int index);
  // The cheapest offset over component c's best from changing one row (to its
  // miss or to a free column): a real, distinct solution found without a
  // Murty step. +inf if there is none.
  double SingleChangeOffset(int c);
};

bool AssignmentSolver::Impl::Extend(int c, int index) {
  std::vector<double>& costs = solution_costs[c];
  while (static_cast<int>(costs.size()) <= index) {
    double cost;
    if (!rankers[c].Next(&cost, &row_cols, &row_costs)) return false;
    costs.push_back(cost);
    solutions[c].insert(solutions[c].end(), row_cols.begin(), row_cols.end());
    solution_row_costs[c].insert(solution_row_costs[c].end(), row_costs.begin(), row_costs.end());
  }
  return true;
}

double AssignmentSolver::Impl::SingleChangeOffset(int c) {
  const AssignmentProblem& sub = subproblems[c];
  const int* cols = solutions[c].data();
  const double* costs = solution_row_costs[c].data();
  col_used.assign(sub.num_cols(), 0);
  for (int i = 0; i < sub.num_rows(); ++i) {
    if (cols[i] >= 0) col_used[cols[i]] = 1;
  }
  double best = kInf;
  for (int i = 0; i < sub.num_rows(); ++i) {
    if (cols[i] >= 0 && sub.has_miss(i)) best = std::min(best, sub.miss_cost(i) - costs[i]);
    for (int index = sub.row_begin(i); index < sub.row_end(i); ++index) {
      if (!col_used[sub.candidate_col(index)]) {
        best = std::min(best, sub.candidate_cost(index) - costs[i]);
      }
    }
  }
  return best;
}

std::vector<Assignment> AssignmentSolver::Impl::RankWhole(const AssignmentProblem& problem, int k,
                                                          const RankOptions& options) {
  std::vector<Assignment> result;
  if (!ranker.Start(problem, k, options, options.max_cost)) return result;
  Assignment assignment;
  while (ranker.Next(&assignment.cost, &assignment.row_to_col)) result.push_back(assignment);
  return result;
}

std::vector<Assignment> AssignmentSolver::Impl::RankByComponents(const AssignmentProblem& problem,
                                                                 int k,
                                                                 const RankOptions& options) {
  const int n = problem.num_rows();
  const int m = problem.num_cols();
  std::vector<Assignment> result;

  parent.resize(n + m);
  std::iota(parent.begin(), parent.end(), 0);
  for (int row = 0; row < n; ++row) {
    for (int index = problem.row_begin(row); index < problem.row_end(row); ++index) {
      const int a = FindRoot(parent, row);
      const int b = FindRoot(parent, n + problem.candidate_col(index));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  // Components in order of their first row; rows without candidates can only
  // miss and are settled here.
  component_of_root.assign(n + m, -1);
  std::vector<int>& counts = component_start;
  counts.clear();
  int num_components = 0;
  row_component.assign(n, -1);
  for (int row = 0; row < n; ++row) {
    if (problem.row_begin(row) == problem.row_end(row)) {
      if (!problem.has_miss(row)) return result;
      continue;
    }
    const int root = FindRoot(parent, row);
    if (component_of_root[root] < 0) {
      component_of_root[root] = num_components++;
      counts.push_back(0);
    }
    row_component[row] = component_of_root[root];
    ++counts[row_component[row]];
  }
  // Counts -> offsets.
  component_start.insert(component_start.begin(), 0);
  for (int c = 0; c < num_components; ++c) component_start[c + 1] += component_start[c];
  component_rows.resize(component_start.back());
  component_fill.assign(component_start.begin(), component_start.end() - 1);
  for (int row = 0; row < n; ++row) {
    if (row_component[row] >= 0) component_rows[component_fill[row_component[row]]++] = row;
  }

  if (static_cast<int>(subproblems.size()) < num_components) subproblems.resize(num_components);
  local_col.assign(m, -1);
  global_cols.clear();
  global_cols_start.assign(1, 0);
  for (int c = 0; c < num_components; ++c) {
    const int begin = component_start[c];
    const int end = component_start[c + 1];
    const int first_col = static_cast<int>(global_cols.size());
    for (int i = begin; i < end; ++i) {
      const int row = component_rows[i];
      for (int index = problem.row_begin(row); index < problem.row_end(row); ++index) {
        const int col = problem.candidate_col(index);
        if (local_col[col] < 0) {
          local_col[col] = static_cast<int>(global_cols.size()) - first_col;
          global_cols.push_back(col);
        }
      }
    }
    // Local columns in global order keep each row's candidates sorted, so
    // Finalize() has nothing to sort.
    std::sort(global_cols.begin() + first_col, global_cols.end());
    for (int j = first_col; j < static_cast<int>(global_cols.size()); ++j) {
      local_col[global_cols[j]] = j - first_col;
    }
    AssignmentProblem& sub = subproblems[c];
    sub.Reset(end - begin, static_cast<int>(global_cols.size()) - first_col);
    for (int i = begin; i < end; ++i) {
      const int row = component_rows[i];
      for (int index = problem.row_begin(row); index < problem.row_end(row); ++index) {
        sub.AddCandidate(i - begin, local_col[problem.candidate_col(index)],
                         problem.candidate_cost(index));
      }
      sub.SetMissCost(i - begin, problem.miss_cost(row));
    }
    sub.Finalize();
    global_cols_start.push_back(static_cast<int>(global_cols.size()));
  }

  RankOptions component_options = options;
  component_options.use_components = false;
  component_options.max_cost = kInf;

  // One ranker per component, all alive during the merge; each starts with
  // its best.
  if (static_cast<int>(rankers.size()) < num_components) rankers.resize(num_components);
  solution_costs.resize(std::max<size_t>(solution_costs.size(), num_components));
  solutions.resize(std::max<size_t>(solutions.size(), num_components));
  solution_row_costs.resize(std::max<size_t>(solution_row_costs.size(), num_components));
  pick_a.resize(std::max<size_t>(pick_a.size(), num_components));
  pick_b.resize(std::max<size_t>(pick_b.size(), num_components));
  double best_total = 0;
  for (int row = 0; row < n; ++row) {
    if (row_component[row] < 0) best_total += problem.miss_cost(row);
  }
  second_offsets.clear();
  for (int c = 0; c < num_components; ++c) {
    solution_costs[c].clear();
    solutions[c].clear();
    solution_row_costs[c].clear();
    pick_a[c].clear();
    pick_b[c].clear();
    if (!rankers[c].Start(subproblems[c], k, component_options, kInf) || !Extend(c, 0)) {
      return result;
    }
    best_total += solution_costs[c][0];
    const double offset = SingleChangeOffset(c);
    if (offset < kInf) second_offsets.push_back(offset);
  }
  // With a cost cap each component may only exceed its own optimum by the
  // cap's slack over the sum of all optima.
  double limit = kInf;
  if (options.max_cost < kInf) {
    if (best_total > options.max_cost) return result;
    limit = options.max_cost - best_total;
  }
  // The best, the single deviations (one component changed in one row) and
  // the double deviations are distinct solutions, so the K-th smallest of
  // their offsets bounds the final K-th offset: no component entry and no
  // partial combination beyond it is ever needed.
  std::sort(second_offsets.begin(), second_offsets.end());
  if (static_cast<int>(second_offsets.size()) > k) second_offsets.resize(k);
  deviation_offsets.assign(1, 0.0);
  for (size_t i = 0; i < second_offsets.size(); ++i) {
    deviation_offsets.push_back(second_offsets[i]);
    for (size_t j = i + 1; j < second_offsets.size(); ++j) {
      deviation_offsets.push_back(second_offsets[i] + second_offsets[j]);
    }
  }
  if (static_cast<int>(deviation_offsets.size()) >= k) {
    std::nth_element(deviation_offsets.begin(), deviation_offsets.begin() + (k - 1),
                     deviation_offsets.end());
    limit = std::min(limit, Loosened(deviation_offsets[k - 1]));
  }

  merged.assign(1, 0.0);
  std::vector<Frontier>& frontier = frontier_heap;
  const auto push = [&frontier](double offset, int a, int b) {
    frontier.push_back({offset, a, b});
    std::push_heap(frontier.begin(), frontier.end(), FrontierAfter());
  };
  for (int c = 0; c < num_components; ++c) {
    // Entries of this component that cost more than the current K-th offset
    // can never enter the top K (every earlier combination with its best beats them).
    double bound = limit;
    if (static_cast<int>(merged.size()) == k) bound = std::min(bound, Loosened(merged.back()));
    rankers[c].SetMaxCost(solution_costs[c][0] + bound);

    const std::vector<double>& costs = solution_costs[c];
    next_merged.clear();
    frontier.clear();
    push(0.0, 0, 0);
    while (!frontier.empty() && static_cast<int>(next_merged.size()) < k) {
      std::pop_heap(frontier.begin(), frontier.end(), FrontierAfter());
      const auto [offset, a, b] = frontier.back();
      frontier.pop_back();
      next_merged.push_back(offset);
      pick_a[c].push_back(a);
      pick_b[c].push_back(b);
      const double a_offset = costs[a] - costs[0];
      if (b + 1 < static_cast<int>(merged.size()) && a_offset + merged[b + 1] <= limit) {
        push(a_offset + merged[b + 1], a, b + 1);
      }
      if (b == 0 && Extend(c, a + 1)) {
        const double next_offset = costs[a + 1] - costs[0];
        if (next_offset <= limit) push(next_offset, a + 1, 0);
      }
    }
    merged.swap(next_merged);
  }

  // Rows without candidates miss; the others take their component's entry.
  std::vector<double>& cost_of_row = row_costs;
  result.resize(merged.size());
  for (int t = 0; t < static_cast<int>(merged.size()); ++t) {
    Assignment& assignment = result[t];
    assignment.row_to_col.assign(n, -1);
    cost_of_row.resize(n);
    for (int row = 0; row < n; ++row) {
      if (row_component[row] < 0) cost_of_row[row] = problem.miss_cost(row);
    }
    int entry = t;
    for (int c = num_components - 1; c >= 0; --c) {
      const int a = pick_a[c][entry];
      const int begin = component_start[c];
      const int size = component_start[c + 1] - begin;
      const size_t offset = static_cast<size_t>(a) * size;
      const int* local = &solutions[c][offset];
      const double* local_costs = &solution_row_costs[c][offset];
      const int* cols = &global_cols[global_cols_start[c]];
      for (int i = 0; i < size; ++i) {
        const int row = component_rows[begin + i];
        assignment.row_to_col[row] = local[i] < 0 ? -1 : cols[local[i]];
        cost_of_row[row] = local_costs[i];
      }
      entry = pick_b[c][entry];
    }
    // Row-order sum, like the whole-problem ranker.
    assignment.cost = 0;
    for (int row = 0; row < n; ++row) assignment.cost += cost_of_row[row];
  }
  return result;
}

AssignmentSolver::AssignmentSolver() : impl_(std::make_unique<Impl>()) {}
AssignmentSolver::~AssignmentSolver() = default;
AssignmentSolver::AssignmentSolver(AssignmentSolver&&) noexcept = default;
AssignmentSolver& AssignmentSolver::operator=(AssignmentSolver&&) noexcept = default;

std::optional<Assignment> AssignmentSolver::Solve(const AssignmentProblem& problem) {
  const AssignmentProblem& finalized = impl_->Finalized(problem);
  RankOptions options;
  options.use_components = false;
  Assignment assignment;
  if (!impl_->ranker.Start(finalized, 1, options, kInf) ||
      !impl_->ranker.Next(&assignment.cost, &assignment.row_to_col)) {
    return std::nullopt;
  }
  return assignment;
}

std::vector<Assignment> AssignmentSolver::Rank(const AssignmentProblem& problem, int k,
                                               const RankOptions& options) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    throw Error(ErrorCode::kInvalidArgument, "invalid ranking options: " + problems.front());
  }
  if (k < 0) {
    throw Error(ErrorCode::kInvalidArgument,
                "the number of assignments to rank must be >= 0, got " + std::to_string(k));
  }
  if (k == 0) return {};
  const AssignmentProblem& finalized = impl_->Finalized(problem);
  // Sums in different orders round differently: a solution costing exactly
  // max_cost must not be lost to the last bit.
  RankOptions capped = options;
  if (capped.max_cost < kInf) {
    capped.max_cost += kCapTolerance * std::max(1.0, std::abs(capped.max_cost));
  }
  if (!options.use_components) return impl_->RankWhole(finalized, k, capped);
  return impl_->RankByComponents(finalized, k, capped);
}

std::vector<HypothesisAssignment> AssignmentSolver::RankHypotheses(
    const std::vector<const AssignmentProblem*>& problems, const std::vector<double>& prior_costs,
    int k, const RankOptions& options) {
  if (problems.size() != prior_costs.size()) {
    throw Error(ErrorCode::kInvalidArgument,
                "RankHypotheses needs one prior cost per problem, got " +
                    std::to_string(prior_costs.size()) + " for " + std::to_string(problems.size()) +
                    " problems");
  }
  for (size_t h = 0; h < problems.size(); ++h) {
    if (!problems[h] || !std::isfinite(prior_costs[h])) {
      throw Error(ErrorCode::kInvalidArgument,
                  "hypothesis " + std::to_string(h) + " has no problem or a non-finite prior cost");
    }
  }
  if (k < 0) {
    throw Error(ErrorCode::kInvalidArgument,
                "the number of assignments to rank must be >= 0, got " + std::to_string(k));
  }
  std::vector<HypothesisAssignment> result;
  if (k == 0) return result;

  // Each hypothesis' optimum is a lower bound on all of its totals.
  std::vector<std::pair<double, int>> order;  // (lower bound, hypothesis)
  for (size_t h = 0; h < problems.size(); ++h) {
    const std::optional<Assignment> best = Solve(*problems[h]);
    if (best) order.emplace_back(prior_costs[h] + best->cost, static_cast<int>(h));
  }
  std::sort(order.begin(), order.end());
  const auto before = [](const HypothesisAssignment& a, const HypothesisAssignment& b) {
    return a.total_cost != b.total_cost ? a.total_cost < b.total_cost : a.hypothesis < b.hypothesis;
  };
  for (const auto& [lower_bound, h] : order) {
    const bool full = static_cast<int>(result.size()) == k;
    if (lower_bound > options.max_cost || (full && lower_bound > result.back().total_cost)) {
      break;  // later hypotheses start even higher
    }
    RankOptions capped = options;
    double cap = options.max_cost;
    if (full) cap = std::min(cap, result.back().total_cost);
    capped.max_cost = cap - prior_costs[h];
    std::vector<Assignment> ranked = Rank(*problems[h], k, capped);
    std::vector<HypothesisAssignment> merged;
    merged.reserve(result.size() + ranked.size());
    std::vector<HypothesisAssignment> fresh;
    fresh.reserve(ranked.size());
    for (Assignment& assignment : ranked) {
      fresh.push_back({h, prior_costs[h] + assignment.cost, std::move(assignment)});
    }
    // Stable: equal totals keep earlier hypotheses first, then rank order.
    std::merge(std::make_move_iterator(result.begin()), std::make_move_iterator(result.end()),
               std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()),
               std::back_inserter(merged), before);
    if (static_cast<int>(merged.size()) > k) merged.resize(k);
    result.swap(merged);
  }
  return result;
}

namespace {

// One solver per thread keeps the free functions allocation-free once warm.
AssignmentSolver& ThreadSolver() {
  thread_local AssignmentSolver solver;
  return solver;
}

}  // namespace

std::optional<Assignment> SolveAssignment(const AssignmentProblem& problem) {
  return ThreadSolver().Solve(problem);
}

std::vector<Assignment> RankAssignments(const AssignmentProblem& problem, int k,
                                        const RankOptions& options) {
  return ThreadSolver().Rank(problem, k, options);
}

std::vector<HypothesisAssignment> RankHypotheses(
    const std::vector<const AssignmentProblem*>& problems, const std::vector<double>& prior_costs,
    int k, const RankOptions& options) {
  return ThreadSolver().RankHypotheses(problems, prior_costs, k, options);
}

}  // namespace swarmtrack
