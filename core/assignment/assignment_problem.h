#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// A rectangular sparse assignment problem. Rows must each take one column or
// their miss option; columns take at most one row. Candidates are sparse
// (CSR). A row with miss_cost = +inf must be assigned.
//
// Candidates may be added in any order; Finalize() sorts them into CSR
// (row-major, columns ascending). A repeated (row, col) keeps its lowest cost,
// so ranking never yields the same assignment twice. The CSR accessors need a
// finalized problem; the solvers accept either (they finalize a copy).
class AssignmentProblem {
 public:
  AssignmentProblem() = default;
  AssignmentProblem(int num_rows, int num_cols);

  // Clears the problem for reuse with new sizes; keeps the buffers.
  void Reset(int num_rows, int num_cols);
  void Reserve(int num_candidates);

  // Throws Error(kInvalidArgument) for an index out of range or a cost that is
  // not finite.
  void AddCandidate(int row, int col, double cost);
  // cost must be finite or +inf (row must be assigned); default +inf.
  void SetMissCost(int row, double cost);
  void Finalize();
  bool finalized() const { return finalized_; }

  int num_rows() const { return num_rows_; }
  int num_cols() const { return num_cols_; }

  // CSR accessors (finalized problems only): row r's candidates are the
  // indices [row_begin(r), row_end(r)), columns strictly increasing.
  int num_candidates() const {
    CheckFinalized();
    return static_cast<int>(cols_.size());
  }
  int row_begin(int row) const {
    CheckFinalized();
    return row_start_[row];
  }
  int row_end(int row) const {
    CheckFinalized();
    return row_start_[row + 1];
  }
  int candidate_col(int index) const { return cols_[index]; }
  double candidate_cost(int index) const { return costs_[index]; }
  double miss_cost(int row) const { return miss_costs_[row]; }
  bool has_miss(int row) const { return miss_costs_[row] < kInfinity; }

  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

 private:
  void CheckFinalized() const {
    if (!finalized_) ThrowNotFinalized();
  }
  [[noreturn]] static void ThrowNotFinalized();

  int num_rows_ = 0;
  int num_cols_ = 0;
  bool finalized_ = true;
  std::vector<int> rows_;  // candidate rows, in insertion order until Finalize()
  std::vector<int> cols_;
  std::vector<double> costs_;
  std::vector<int> row_start_;  // CSR offsets, num_rows_ + 1 entries
  std::vector<double> miss_costs_;
};

struct Assignment {
  double cost = 0;
  std::vector<int> row_to_col;  // -1 = row takes its miss option
};

// The cost of row_to_col summed in row order, or nullopt if it is not a
// feasible assignment of the problem (wrong size, not a candidate, a column
// taken twice, or a miss where the miss cost is +inf).
std::optional<double> EvaluateAssignment(const AssignmentProblem& problem,
                                         const std::vector<int>& row_to_col);

// Options for speed experiments; the defaults are the fastest.
struct RankOptions {
  bool use_components = true;  // rank connected components separately, then merge lazily
  bool inherit_duals = true;   // Murty children start from the parent's duals and solution
  bool bounded_queue = true;   // keep only the K best candidates; stop Dijkstra early
  bool slack_order = true;     // partition rows in order of decreasing slack
  // Skip solutions costing more than this (compared with a relative tolerance
  // of 1e-9, so that rounding never drops a solution costing exactly this).
  double max_cost = AssignmentProblem::kInfinity;

  std::vector<std::string> Validate() const;
};

// Optimal assignment; nullopt when infeasible (detected explicitly, never loops).
std::optional<Assignment> SolveAssignment(const AssignmentProblem& problem);

// The k best distinct assignments in non-decreasing cost order (fewer if fewer
// exist, or if fewer cost at most options.max_cost). Assignment::cost is the
// row-order sum of the chosen costs. Ties are broken deterministically; which
// of several equal-cost solutions is listed may depend on the options, the
// costs never do. Throws Error(kInvalidArgument) for k < 0 or invalid options.
std::vector<Assignment> RankAssignments(const AssignmentProblem& problem, int k,
                                        const RankOptions& options = {});

// One entry of a joint ranking over several hypotheses (e.g. the kept
// configurations of a beam), each with its own problem and prior cost.
struct HypothesisAssignment {
  int hypothesis = 0;     // index into the problems given
  double total_cost = 0;  // prior cost of the hypothesis + assignment.cost
  Assignment assignment;
};

// The k best (hypothesis, assignment) pairs by prior_costs[h] + assignment
// cost, in non-decreasing order; ties by hypothesis index, then rank. Every
// hypothesis is solved once; only those whose optimum can still enter the
// list are ranked, capped at the current k-th total. options.max_cost caps
// the total. Throws Error(kInvalidArgument) if the sizes differ, a prior is
// not finite, or k < 0.
std::vector<HypothesisAssignment> RankHypotheses(
    const std::vector<const AssignmentProblem*>& problems, const std::vector<double>& prior_costs,
    int k, const RankOptions& options = {});

// The working buffers of the functions above, reused across calls: once warm,
// a call allocates little more than its results. The free functions use one
// solver per thread. An AssignmentSolver is not thread-safe: one per thread.
class AssignmentSolver {
 public:
  AssignmentSolver();
  ~AssignmentSolver();
  AssignmentSolver(AssignmentSolver&&) noexcept;
  AssignmentSolver& operator=(AssignmentSolver&&) noexcept;

  std::optional<Assignment> Solve(const AssignmentProblem& problem);
  std::vector<Assignment> Rank(const AssignmentProblem& problem, int k,
                               const RankOptions& options = {});
  std::vector<HypothesisAssignment> RankHypotheses(
      const std::vector<const AssignmentProblem*>& problems, const std::vector<double>& prior_costs,
      int k, const RankOptions& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmtrack
