#include "core/assignment/murty_ranker.h"

#include "core/base/error.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace swarmtrack {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using HeapItem = std::pair<double, int>;

// Queue order: a is worse than b (ties by insertion order keep results deterministic).
struct Worse {
  template <typename Entry>
  bool operator()(const Entry& a, const Entry& b) const {
    return a.cost != b.cost ? a.cost > b.cost : a.sequence > b.sequence;
  }
};

}  // namespace

void MurtyRanker::Build(const AssignmentProblem& problem) {
  num_rows_ = problem.num_rows();
  num_real_cols_ = problem.num_cols();
  num_cols_ = num_real_cols_ + num_rows_;

  row_start_.resize(num_rows_ + 1);
  edge_col_.clear();
  edge_row_.clear();
  edge_cost_.clear();
  for (int row = 0; row < num_rows_; ++row) {
    row_start_[row] = static_cast<int>(edge_col_.size());
    for (int index = problem.row_begin(row); index < problem.row_end(row); ++index) {
      edge_col_.push_back(problem.candidate_col(index));
      edge_row_.push_back(row);
      edge_cost_.push_back(problem.candidate_cost(index));
    }
    if (problem.has_miss(row)) {
      edge_col_.push_back(num_real_cols_ + row);
      edge_row_.push_back(row);
      edge_cost_.push_back(problem.miss_cost(row));
    }
  }
  const int num_edges = static_cast<int>(edge_col_.size());
  row_start_[num_rows_] = num_edges;

  col_start_.assign(num_cols_ + 1, 0);
  for (int col : edge_col_) ++col_start_[col + 1];
  num_edge_cols_ = 0;
  for (int col = 0; col < num_cols_; ++col) {
    num_edge_cols_ += col_start_[col + 1] > 0;
    col_start_[col + 1] += col_start_[col];
  }
  col_fill_.assign(col_start_.begin(), col_start_.end() - 1);
  col_edges_.resize(num_edges);
  for (int edge = 0; edge < num_edges; ++edge) col_edges_[col_fill_[edge_col_[edge]]++] = edge;

  forbidden_.assign(num_edges, 0);
  row_fixed_.assign(num_rows_, 0);
  col_removed_.assign(num_cols_, 0);
  loaded_rows_.clear();
  loaded_cols_.clear();
  loaded_edges_.clear();
  row_edge_.assign(num_rows_, -1);
  col_owner_.assign(num_cols_, -1);
  u_.assign(num_rows_, 0.0);
  v_.assign(num_cols_, 0.0);
  dist_.resize(num_cols_);
  pred_.resize(num_cols_);
  seen_.assign(num_cols_, 0);
  done_.assign(num_cols_, 0);
  stamp_ = 0;
}

bool MurtyRanker::Prunable(double lower_bound) const {
  if (lower_bound > max_cost_) return true;
  if (options_.bounded_queue) {
    const int capacity = k_ - emitted_;
    if (static_cast<int>(queue_.size()) >= capacity && lower_bound >= queue_.front().cost) {
      return true;
    }
  }
  return false;
}

void MurtyRanker::SetU(int row, double value) {
  if (logging_) u_log_.push_back({row, u_[row]});
  u_[row] = value;
}

void MurtyRanker::SetV(int col, double value) {
  if (logging_) v_log_.push_back({col, v_[col]});
  v_[col] = value;
}

void MurtyRanker::SetRowEdge(int row, int edge) {
  if (logging_) row_edge_log_.push_back({row, row_edge_[row]});
  row_edge_[row] = edge;
}

void MurtyRanker::SetColOwner(int col, int row) {
  if (logging_) col_owner_log_.push_back({col, col_owner_[col]});
  col_owner_[col] = row;
}

void MurtyRanker::Undo() {
  for (auto it = u_log_.rbegin(); it != u_log_.rend(); ++it) u_[it->index] = it->old_value;
  for (auto it = v_log_.rbegin(); it != v_log_.rend(); ++it) v_[it->index] = it->old_value;
  for (auto it = row_edge_log_.rbegin(); it != row_edge_log_.rend(); ++it) {
    row_edge_[it->index] = it->old_value;
  }
  for (auto it = col_owner_log_.rbegin(); it != col_owner_log_.rend(); ++it) {
    col_owner_[it->index] = it->old_value;
  }
  u_log_.clear();
  v_log_.clear();
  row_edge_log_.clear();
  col_owner_log_.clear();
}

void MurtyRanker::NewSearch() {
  if (++stamp_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(done_.begin(), done_.end(), 0);
    stamp_ = 1;
  }
  heap_.clear();
  settled_.clear();
}

void MurtyRanker::Relax(int col, double dist, int edge) {
  if (seen_[col] != stamp_ || dist < dist_[col]) {
    seen_[col] = stamp_;
    dist_[col] = dist;
    pred_[col] = edge;
    heap_.emplace_back(dist, col);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<HeapItem>());
  }
}

bool MurtyRanker::PopHeap(double* dist, int* col) {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<HeapItem>());
    const HeapItem item = heap_.back();
    heap_.pop_back();
    if (done_[item.second] == stamp_ || item.first > dist_[item.second]) continue;  // stale
    *dist = item.first;
    *col = item.second;
    return true;
  }
  return false;
}

MurtyRanker::PathResult MurtyRanker::Augment(int row, bool prune, double base, double* delta) {
  NewSearch();
  double u_row = kInf;
  for (int edge = row_start_[row]; edge < row_start_[row + 1]; ++edge) {
    if (Allowed(edge)) u_row = std::min(u_row, edge_cost_[edge] - v_[edge_col_[edge]]);
  }
  if (u_row == kInf) return PathResult::kInfeasible;
  SetU(row, u_row);
  // Path lengths from which the child cannot enter the list: such columns are
  // never queued (Prunable() in terms of the path length).
  double queue_limit = kInf;
  double cap_limit = kInf;
  if (prune) {
    cap_limit = max_cost_ - base - u_row;
    if (options_.bounded_queue && static_cast<int>(queue_.size()) >= k_ - emitted_) {
      queue_limit = queue_.front().cost - base - u_row;
    }
  }
  const auto pruned = [&](double dist) { return dist >= queue_limit || dist > cap_limit; };
  for (int edge = row_start_[row]; edge < row_start_[row + 1]; ++edge) {
    if (!Allowed(edge)) continue;
    const int col = edge_col_[edge];
    const double dist = edge_cost_[edge] - u_row - v_[col];
    if (!pruned(dist)) Relax(col, dist, edge);
  }

  int end = -1;
  double length = 0;
  double dist;
  int col;
  while (PopHeap(&dist, &col)) {
    done_[col] = stamp_;
    settled_.push_back(col);
    const int owner = col_owner_[col];
    if (owner < 0) {
      end = col;
      length = dist;
      break;
    }
    const double u_owner = u_[owner];
    const int matched = row_edge_[owner];
    for (int edge = row_start_[owner]; edge < row_start_[owner + 1]; ++edge) {
      if (edge == matched || !Allowed(edge)) continue;
      const int next = edge_col_[edge];
      if (done_[next] == stamp_) continue;
      const double next_dist = dist + edge_cost_[edge] - u_owner - v_[next];
      if (!pruned(next_dist)) Relax(next, next_dist, edge);
    }
  }
  if (end < 0) return prune ? PathResult::kPruned : PathResult::kInfeasible;

  for (int settled : settled_) SetV(settled, v_[settled] + dist_[settled] - length);
  for (int at = end;;) {
    const int edge = pred_[at];
    const int path_row = edge_row_[edge];
    const int old_edge = row_edge_[path_row];
    *delta += edge_cost_[edge] - (old_edge >= 0 ? edge_cost_[old_edge] : 0.0);
    SetRowEdge(path_row, edge);
    SetColOwner(at, path_row);
    if (path_row == row) break;
    at = edge_col_[old_edge];
  }
  for (int settled : settled_) {
    const int owner = col_owner_[settled];
    SetU(owner, edge_cost_[row_edge_[owner]] - v_[settled]);
  }
  return PathResult::kFound;
}

void MurtyRanker::Repair(int freed, double* delta) {
  // Backward Dijkstra over alternating paths freed <- row -> its column. Moving
  // the rows of the path to `freed` frees its last column y and changes the
  // cost by dist(y) - v[y] + v[freed]; stopping at `freed` itself (target
  // -v[freed]) only raises v[freed] to 0.
  NewSearch();
  Relax(freed, 0.0, -1);
  double best = kInf;
  int best_col = -1;
  double dist;
  int col;
  while (PopHeap(&dist, &col)) {
    if (dist >= best) break;
    done_[col] = stamp_;
    settled_.push_back(col);
    const double target = dist - v_[col];
    if (target < best) {
      best = target;
      best_col = col;
    }
    const double v_col = v_[col];
    for (int k = col_start_[col]; k < col_start_[col + 1]; ++k) {
      const int edge = col_edges_[k];
      if (forbidden_[edge]) continue;
      const int row = edge_row_[edge];
      const int matched = row_edge_[row];
      if (row_fixed_[row] || matched < 0 || matched == edge) continue;
      const int next = edge_col_[matched];
      if (done_[next] == stamp_) continue;
      Relax(next, dist + edge_cost_[edge] - u_[row] - v_col, edge);
    }
  }
  for (int settled : settled_) SetV(settled, v_[settled] + best - dist_[settled]);
  if (best_col != freed) {
    SetColOwner(best_col, -1);
    for (int at = best_col; at != freed;) {
      const int edge = pred_[at];
      const int row = edge_row_[edge];
      *delta += edge_cost_[edge] - edge_cost_[row_edge_[row]];
      SetRowEdge(row, edge);
      at = edge_col_[edge];
      SetColOwner(at, row);
    }
  }
  for (int settled : settled_) {
    const int owner = col_owner_[settled];
    if (owner >= 0) SetU(owner, edge_cost_[row_edge_[owner]] - v_[settled]);
  }
}

bool MurtyRanker::SolveFromScratch() {
  for (int row = 0; row < num_rows_; ++row) {
    if (!row_fixed_[row]) SetRowEdge(row, -1);
  }
  for (int col = 0; col < num_cols_; ++col) {
    if (col_removed_[col]) continue;
    SetColOwner(col, -1);
    SetV(col, 0.0);
  }
  // Cheap start: a row whose cheapest column is still free takes it (v = 0,
  // so u = that cost keeps every reduced cost non-negative).
  for (int row = 0; row < num_rows_; ++row) {
    if (row_fixed_[row]) continue;
    int best_edge = -1;
    for (int edge = row_start_[row]; edge < row_start_[row + 1]; ++edge) {
      if (Allowed(edge) && (best_edge < 0 || edge_cost_[edge] < edge_cost_[best_edge])) {
        best_edge = edge;
      }
    }
    if (best_edge < 0) return false;
    if (col_owner_[edge_col_[best_edge]] < 0) {
      SetRowEdge(row, best_edge);
      SetColOwner(edge_col_[best_edge], row);
      SetU(row, edge_cost_[best_edge]);
    }
  }
  for (int row = 0; row < num_rows_; ++row) {
    if (row_fixed_[row] || row_edge_[row] >= 0) continue;
    double delta = 0;
    if (Augment(row, false, 0.0, &delta) != PathResult::kFound) return false;
  }
  return true;
}

bool MurtyRanker::SolveChild(int row, double parent_cost, bool prune, double* cost) {
  if (!options_.inherit_duals) {
    if (!SolveFromScratch()) return false;
    *cost = CurrentCost();
    return true;
  }
  const int old_edge = row_edge_[row];
  const int freed = edge_col_[old_edge];
  double base = parent_cost - edge_cost_[old_edge];
  SetRowEdge(row, -1);
  SetColOwner(freed, -1);
  // A freed miss column is private to `row`, whose edge to it is forbidden.
  // When `freed` is the only free column, every path must end there and its
  // dual needs no repair.
  // The path then ends at `freed` and the child costs v[freed] less than its
  // length says, which the early stop must allow for.
  double prune_base = base;
  if (freed < num_real_cols_ && v_[freed] < 0) {
    const int free_cols = num_edge_cols_ - (num_rows_ - 1);
    if (free_cols > 1) {
      double delta = 0;
      Repair(freed, &delta);
      base += delta;
      prune_base = base;
    } else {
      prune_base = base + v_[freed];
    }
  }
  double delta = 0;
  if (Augment(row, prune, prune_base, &delta) != PathResult::kFound) return false;
  *cost = base + delta;
  return true;
}

double MurtyRanker::CurrentCost() const {
  double cost = 0;
  for (int row = 0; row < num_rows_; ++row) cost += edge_cost_[row_edge_[row]];
  return cost;
}

void MurtyRanker::FixRow(int row) {
  row_fixed_[row] = 1;
  const int col = edge_col_[row_edge_[row]];
  col_removed_[col] = 1;
  loaded_rows_.push_back(row);
  loaded_cols_.push_back(col);
}

void MurtyRanker::Forbid(int edge) {
  forbidden_[edge] = 1;
  loaded_edges_.push_back(edge);
}

void MurtyRanker::UnloadConstraints() {
  for (int row : loaded_rows_) row_fixed_[row] = 0;
  for (int col : loaded_cols_) col_removed_[col] = 0;
  for (int edge : loaded_edges_) forbidden_[edge] = 0;
  loaded_rows_.clear();
  loaded_cols_.clear();
  loaded_edges_.clear();
}

void MurtyRanker::LoadNode(const Node& node) {
  row_edge_ = node.row_edge;
  u_ = node.u;
  v_ = node.v;
  std::fill(col_owner_.begin(), col_owner_.end(), -1);
  for (int row = 0; row < num_rows_; ++row) col_owner_[edge_col_[row_edge_[row]]] = row;
}

void MurtyRanker::StoreNode(Node* node) const {
  node->row_edge = row_edge_;
  node->u = u_;
  node->v = v_;
}

void MurtyRanker::Push(double cost, int parent, int child) {
  const QueueEntry entry{cost, next_sequence_++, parent, child};
  if (!options_.bounded_queue) {
    queue_.push_back(entry);
    std::push_heap(queue_.begin(), queue_.end(), Worse());
    return;
  }
  queue_.insert(std::lower_bound(queue_.begin(), queue_.end(), entry, Worse()), entry);
  if (static_cast<int>(queue_.size()) > k_ - emitted_) queue_.erase(queue_.begin());
}

void MurtyRanker::Partition(int node_index) {
  Node& node = nodes_[node_index];
  order_.clear();
  for (int row = 0; row < num_rows_; ++row) {
    if (!row_fixed_[row]) order_.push_back(row);
  }
  const bool need_slack = options_.slack_order || options_.bounded_queue;
  if (need_slack) {
    // Slack: the smallest reduced cost of a row's alternatives, a lower bound
    // on what forbidding its current edge adds to the cost.
    slack_.assign(num_rows_, kInf);
    for (int row : order_) {
      double slack = kInf;
      for (int edge = row_start_[row]; edge < row_start_[row + 1]; ++edge) {
        if (edge == row_edge_[row] || !Allowed(edge)) continue;
        slack = std::min(slack, edge_cost_[edge] - u_[row] - v_[edge_col_[edge]]);
      }
      slack_[row] = slack;
    }
  }
  if (options_.slack_order) {
    std::stable_sort(order_.begin(), order_.end(),
                     [this](int a, int b) { return slack_[a] > slack_[b]; });
  }
  node.order = order_;

  logging_ = true;
  for (int i = 0; i < static_cast<int>(order_.size()); ++i) {
    const int row = order_[i];
    if (i > 0) FixRow(order_[i - 1]);
    if (need_slack && (slack_[row] == kInf || Prunable(node.cost + std::max(0.0, slack_[row])))) {
      continue;
    }
    const int old_edge = row_edge_[row];
    forbidden_[old_edge] = 1;
    double cost;
    if (SolveChild(row, node.cost, options_.bounded_queue, &cost) && !Prunable(cost)) {
      Push(cost, node_index, i);
    }
    Undo();
    forbidden_[old_edge] = 0;
  }
  logging_ = false;
}

bool MurtyRanker::PopChild() {
  UnloadConstraints();
  if (queue_.empty()) return false;
  QueueEntry entry;
  if (options_.bounded_queue) {
    entry = queue_.back();
    queue_.pop_back();
  } else {
    std::pop_heap(queue_.begin(), queue_.end(), Worse());
    entry = queue_.back();
    queue_.pop_back();
  }
  // SetMaxCost() may have lowered the cap after this entry was queued; the
  // queue pops in cost order, so nothing cheaper is left.
  if (entry.cost > max_cost_) {
    queue_.clear();
    return false;
  }
  if (num_nodes_ == static_cast<int>(nodes_.size())) nodes_.emplace_back();
  const int index = num_nodes_++;
  const Node& parent = nodes_[entry.parent];
  Node& node = nodes_[index];

  LoadNode(parent);
  for (int row : parent.fixed_rows) FixRow(row);
  for (int edge : parent.forbidden_edges) Forbid(edge);
  for (int i = 0; i < entry.child; ++i) FixRow(parent.order[i]);
  const int row = parent.order[entry.child];
  const int forbidden_edge = row_edge_[row];
  Forbid(forbidden_edge);
  double cost;
  ST_CHECK(SolveChild(row, parent.cost, false, &cost),
           "a queued Murty child must be feasible when rebuilt");

  node.cost = cost;
  StoreNode(&node);
  node.fixed_rows.assign(loaded_rows_.begin(), loaded_rows_.end());
  node.forbidden_edges.assign(loaded_edges_.begin(), loaded_edges_.end());
  current_ = index;
  return true;
}

bool MurtyRanker::Start(const AssignmentProblem& problem, int k, const RankOptions& options,
                        double max_cost) {
  Build(problem);
  options_ = options;
  k_ = k;
  max_cost_ = max_cost;
  emitted_ = 0;
  queue_.clear();
  num_nodes_ = 0;
  next_sequence_ = 0;
  current_ = -1;
  logging_ = false;
  started_ = false;
  if (k <= 0 || !SolveFromScratch()) return false;
  if (nodes_.empty()) nodes_.emplace_back();
  Node& root = nodes_[0];
  num_nodes_ = 1;
  root.cost = CurrentCost();
  if (root.cost > max_cost_) return false;
  StoreNode(&root);
  root.fixed_rows.clear();
  root.forbidden_edges.clear();
  current_ = 0;
  started_ = true;
  return true;
}

bool MurtyRanker::Next(double* cost, std::vector<int>* row_to_col, std::vector<double>* row_costs) {
  if (!started_ || emitted_ >= k_) return false;
  if (emitted_ > 0) {
    Partition(current_);
    if (!PopChild()) {
      started_ = false;
      return false;
    }
  }
  ++emitted_;
  row_to_col->resize(num_rows_);
  if (row_costs) row_costs->resize(num_rows_);
  *cost = 0;
  for (int row = 0; row < num_rows_; ++row) {
    const int edge = row_edge_[row];
    const int col = edge_col_[edge];
    (*row_to_col)[row] = col < num_real_cols_ ? col : -1;
    *cost += edge_cost_[edge];
    if (row_costs) (*row_costs)[row] = edge_cost_[edge];
  }
  return true;
}

}  // namespace swarmtrack
