#include "core/assignment/assignment_problem.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmtrack {

AssignmentProblem::AssignmentProblem(int num_rows, int num_cols) { Reset(num_rows, num_cols); }

void AssignmentProblem::Reset(int num_rows, int num_cols) {
  if (num_rows < 0 || num_cols < 0) {
    throw Error(ErrorCode::kInvalidArgument, "assignment problem sizes must be non-negative, got " +
                                                 std::to_string(num_rows) + " x " +
                                                 std::to_string(num_cols));
  }
  num_rows_ = num_rows;
  num_cols_ = num_cols;
  rows_.clear();
  cols_.clear();
  costs_.clear();
  row_start_.assign(num_rows + 1, 0);
  miss_costs_.assign(num_rows, kInfinity);
  finalized_ = true;
}

void AssignmentProblem::Reserve(int num_candidates) {
  rows_.reserve(num_candidates);
  cols_.reserve(num_candidates);
  costs_.reserve(num_candidates);
}

void AssignmentProblem::AddCandidate(int row, int col, double cost) {
  if (row < 0 || row >= num_rows_ || col < 0 || col >= num_cols_) {
    throw Error(ErrorCode::kInvalidArgument, "assignment candidate (" + std::to_string(row) + ", " +
                                                 std::to_string(col) + ") is outside the " +
                                                 std::to_string(num_rows_) + " x " +
                                                 std::to_string(num_cols_) + " problem");
  }
  if (!std::isfinite(cost)) {
    throw Error(ErrorCode::kInvalidArgument,
                "assignment candidate (" + std::to_string(row) + ", " + std::to_string(col) +
                    ") has a non-finite cost; leave forbidden pairs out instead");
  }
  rows_.push_back(row);
  cols_.push_back(col);
  costs_.push_back(cost);
  finalized_ = false;
}

void AssignmentProblem::SetMissCost(int row, double cost) {
  if (row < 0 || row >= num_rows_) {
    throw Error(ErrorCode::kInvalidArgument, "miss cost for row " + std::to_string(row) +
                                                 " outside 0.." + std::to_string(num_rows_ - 1));
  }
  if (std::isnan(cost) || cost == -kInfinity) {
    throw Error(ErrorCode::kInvalidArgument,
                "miss cost of row " + std::to_string(row) + " must be finite or +inf");
  }
  miss_costs_[row] = cost;
}

void AssignmentProblem::Finalize() {
  if (finalized_) return;
  const int count = static_cast<int>(rows_.size());
  bool sorted = true;
  for (int i = 1; i < count && sorted; ++i) {
    sorted = rows_[i - 1] < rows_[i] || (rows_[i - 1] == rows_[i] && cols_[i - 1] < cols_[i]);
  }
  if (!sorted) {
    std::vector<int> order(count);
    std::iota(order.begin(), order.end(), 0);
    // Stable on equal (row, col) so that ties between duplicates stay deterministic.
    std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
      return rows_[a] != rows_[b] ? rows_[a] < rows_[b] : cols_[a] < cols_[b];
    });
    std::vector<int> rows;
    std::vector<int> cols;
    std::vector<double> costs;
    rows.reserve(count);
    cols.reserve(count);
    costs.reserve(count);
    for (int index : order) {
      if (!rows.empty() && rows.back() == rows_[index] && cols.back() == cols_[index]) {
        costs.back() = std::min(costs.back(), costs_[index]);
        continue;
      }
      rows.push_back(rows_[index]);
      cols.push_back(cols_[index]);
      costs.push_back(costs_[index]);
    }
    rows_.swap(rows);
    cols_.swap(cols);
    costs_.swap(costs);
  }
  row_start_.assign(num_rows_ + 1, 0);
  for (int row : rows_) ++row_start_[row + 1];
  for (int r = 0; r < num_rows_; ++r) row_start_[r + 1] += row_start_[r];
  finalized_ = true;
}

void AssignmentProblem::ThrowNotFinalized() {
  ThrowCheckFailure("finalized_", __FILE__, __LINE__,
                    "AssignmentProblem::Finalize() must be called before reading the CSR");
}

std::optional<double> EvaluateAssignment(const AssignmentProblem& problem,
                                         const std::vector<int>& row_to_col) {
  const AssignmentProblem* finalized = &problem;
  AssignmentProblem copy;
  if (!problem.finalized()) {
    copy = problem;
    copy.Finalize();
    finalized = &copy;
  }
  const AssignmentProblem& p = *finalized;
  if (static_cast<int>(row_to_col.size()) != p.num_rows()) return std::nullopt;
  std::vector<char> used(p.num_cols(), 0);
  double cost = 0;
  for (int row = 0; row < p.num_rows(); ++row) {
    const int col = row_to_col[row];
    if (col == -1) {
      if (!p.has_miss(row)) return std::nullopt;
      cost += p.miss_cost(row);
      continue;
    }
    if (col < 0 || col >= p.num_cols() || used[col]) return std::nullopt;
    used[col] = 1;
    const int begin = p.row_begin(row);
    const int end = p.row_end(row);
    int lo = begin;
    int hi = end;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (p.candidate_col(mid) < col) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    if (lo == end || p.candidate_col(lo) != col) return std::nullopt;
    cost += p.candidate_cost(lo);
  }
  return cost;
}

std::vector<std::string> RankOptions::Validate() const {
  std::vector<std::string> problems;
  if (std::isnan(max_cost)) problems.push_back("max_cost must be a number (use +inf for no cap)");
  return problems;
}

}  // namespace swarmtrack
