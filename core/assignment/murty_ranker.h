#pragma once

#include "core/assignment/assignment_problem.h"

#include <cstdint>
#include <vector>

namespace swarmtrack {

// Murty's K-best ranking of one finalized problem over a sparse shortest
// augmenting path solver (Dijkstra on a binary heap, reduced costs, duals u on
// rows and v on columns). Row r's miss option is a private column
// num_cols + r, so misses are native and never duplicate solutions.
//
// Invariants between searches: reduced costs c - u - v >= 0, = 0 on assigned
// edges, v <= 0, and v = 0 on every free column that a row can still reach.
//
// A Murty child forbids row r's edge to column c and inherits the parent's
// solution (minus r) and duals, so it needs one augmenting path from r. With
// free columns besides c, that is only right after a repair: c is free but
// may carry v[c] < 0, which means another row would rather take c (the
// parent without r is then not optimal). Repair() runs a backward Dijkstra
// from c that either moves a chain of rows onto c, freeing a column whose
// dual then is 0, or raises v[c] to 0. When c is the only free column every
// path ends there, the repair is skipped and the early stop allows for v[c].
//
// Children are evaluated in place with an undo log; only their cost enters
// the queue, and a popped child is rebuilt from its stored parent.
// Internal to core/assignment; one object is reused across problems.
class MurtyRanker {
 public:
  // Copies the problem into its own edge arrays and solves its optimum.
  // Returns false when it is infeasible or costs more than max_cost.
  bool Start(const AssignmentProblem& problem, int k, const RankOptions& options, double max_cost);
  // Tightens the cost cap after Start() (e.g. once the caller knows a bound).
  void SetMaxCost(double max_cost) { max_cost_ = max_cost; }
  // The next best assignment (cost in row order; row_to_col as in Assignment;
  // row_costs, if given, each row's share). False when k were produced or no
  // assignment is left.
  bool Next(double* cost, std::vector<int>* row_to_col, std::vector<double>* row_costs = nullptr);

 private:
  enum class PathResult { kFound, kInfeasible, kPruned };

  struct Node {
    double cost = 0;
    std::vector<int> row_edge;
    std::vector<double> u;
    std::vector<double> v;
    std::vector<int> fixed_rows;       // rows whose assignment is kept
    std::vector<int> forbidden_edges;  // edges excluded from this subproblem
    std::vector<int> order;            // free rows in partition order
  };

  struct QueueEntry {
    double cost;
    int64_t sequence;  // insertion order, breaks cost ties deterministically
    int parent;        // node that was partitioned
    int child;         // index into the parent's partition order
  };

  struct IntChange {
    int index;
    int old_value;
  };
  struct DoubleChange {
    int index;
    double old_value;
  };

  void Build(const AssignmentProblem& problem);
  bool Allowed(int edge) const { return !forbidden_[edge] && !col_removed_[edge_col_[edge]]; }
  bool Prunable(double lower_bound) const;

  void SetU(int row, double value);
  void SetV(int col, double value);
  void SetRowEdge(int row, int edge);
  void SetColOwner(int col, int row);
  void Undo();

  void NewSearch();
  void Relax(int col, double dist, int edge);
  bool PopHeap(double* dist, int* col);

  // One Dijkstra from the free row `row` to a free column; `base` is the cost
  // of the other rows, used for early stopping when `prune` is set.
  PathResult Augment(int row, bool prune, double base, double* delta);
  // Restores the invariants after `col` was freed while v[col] < 0: the best
  // alternating path that moves a row onto `col`, or just v[col] = 0.
  void Repair(int col, double* delta);
  bool SolveFromScratch();
  // Solves the child where row's current edge is forbidden (already flagged).
  bool SolveChild(int row, double parent_cost, bool prune, double* cost);
  double CurrentCost() const;

  void FixRow(int row);
  void Forbid(int edge);
  void UnloadConstraints();
  void LoadNode(const Node& node);
  void StoreNode(Node* node) const;
  void Partition(int node_index);
  bool PopChild();
  void Push(double cost, int parent, int child);

  RankOptions options_;
  int k_ = 0;
  double max_cost_ = AssignmentProblem::kInfinity;
  int num_rows_ = 0;
  int num_real_cols_ = 0;
  int num_cols_ = 0;       // real columns + one miss column per row
  int num_edge_cols_ = 0;  // columns with at least one edge

  // CSR over rows (misses appended as the last edge of their row) and CSC.
  std::vector<int> row_start_;
  std::vector<int> edge_col_;
  std::vector<int> edge_row_;
  std::vector<double> edge_cost_;
  std::vector<int> col_start_;
  std::vector<int> col_edges_;
  std::vector<int> col_fill_;

  // Constraints of the subproblem currently loaded.
  std::vector<uint8_t> forbidden_;
  std::vector<uint8_t> row_fixed_;
  std::vector<uint8_t> col_removed_;
  std::vector<int> loaded_rows_;
  std::vector<int> loaded_cols_;
  std::vector<int> loaded_edges_;

  // Current solution and duals.
  std::vector<int> row_edge_;
  std::vector<int> col_owner_;
  std::vector<double> u_;
  std::vector<double> v_;

  // Dijkstra scratch; stamps avoid clearing per search.
  std::vector<double> dist_;
  std::vector<int> pred_;
  std::vector<uint32_t> seen_;
  std::vector<uint32_t> done_;
  uint32_t stamp_ = 0;
  std::vector<std::pair<double, int>> heap_;
  std::vector<int> settled_;

  // Undo log for evaluating children in place.
  bool logging_ = false;
  std::vector<DoubleChange> u_log_;
  std::vector<DoubleChange> v_log_;
  std::vector<IntChange> row_edge_log_;
  std::vector<IntChange> col_owner_log_;

  std::vector<Node> nodes_;  // popped nodes; buffers reused across problems
  int num_nodes_ = 0;
  int current_ = -1;
  std::vector<QueueEntry> queue_;  // bounded: sorted worst first; else a heap
  int64_t next_sequence_ = 0;
  int emitted_ = 0;
  bool started_ = false;
  std::vector<double> slack_;
  std::vector<int> order_;
};

}  // namespace swarmtrack
