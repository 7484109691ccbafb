#include "core/reconstruction/joint_optimizer.h"

#include "core/assignment/assignment_problem.h"
#include "core/base/error.h"
#include "core/reconstruction/pairing_index.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_map>

namespace swarmtrack {

// The gated candidates of every distinct object history (last pairing,
// older pairing) in the beam, computed once per frame: most configurations
// share most objects' histories, so this saves K~-fold work.
class HistoryCandidates {
 public:
  struct Entry {
    KineticPosition predicted;                 // the model's prediction for frame t
    std::vector<std::pair<int, double>> near;  // (pairing, deviation <= eps_k)
  };

  static uint64_t Key(int32_t last, int32_t older) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(last)) << 32) |
           static_cast<uint32_t>(older);
  }

  HistoryCandidates(const std::vector<std::shared_ptr<ConfigurationNode>>& beam,
                    const FramePairings& frame, KineticModel model, double threshold) {
    const bool smooth = KineticHistory(model) == 2;
    std::vector<std::pair<int32_t, int32_t>> histories;
    for (const auto& node : beam) {
      const ConfigurationNode* grand = node->parent.get();
      for (size_t s = 0; s < node->slots.size(); ++s) {
        const int32_t last = node->slots[s];
        if (last == kDummy) continue;
        const int32_t older = smooth && grand != nullptr ? SlotAt(grand->slots, s) : kDummy;
        if (index_.emplace(Key(last, older), static_cast<int>(histories.size())).second) {
          histories.emplace_back(last, older);
        }
      }
    }
    entries_.resize(histories.size());
    if (beam.empty()) return;
    const FramePairings& last_frame = *beam.front()->frame;
    const ConfigurationNode* grand = beam.front()->parent.get();
    const PairingIndex pairing_index(model, frame, threshold);
    tbb::parallel_for(size_t(0), histories.size(), [&](size_t h) {
      const auto [last, older] = histories[h];
      Entry& entry = entries_[h];
      const KineticPosition position = KineticPositionOf(model, last_frame, last);
      entry.predicted = position;
      if (older != kDummy) {
        entry.predicted = 2.0 * position - KineticPositionOf(model, *grand->frame, older);
      }
      pairing_index.VisitNear(entry.predicted, threshold, [&](int p, double deviation) {
        entry.near.emplace_back(p, deviation);
      });
    });
  }

  const Entry& Find(int32_t last, int32_t older) const {
    return entries_[index_.at(Key(last, older))];
  }

 private:
  std::unordered_map<uint64_t, int> index_;
  std::vector<Entry> entries_;
};

namespace {

// Hash of a slot vector that ignores trailing dummies (slot vectors of
// different lengths that agree are the same configuration).
uint64_t HashSlots(const SlotPairings& slots) {
  size_t end = slots.size();
  while (end > 0 && slots[end - 1] == kDummy) --end;
  uint64_t hash = 1469598103934665603ull;
  for (size_t i = 0; i < end; ++i) {
    hash ^= static_cast<uint64_t>(static_cast<uint32_t>(slots[i])) + 0x9e3779b97f4a7c15ull;
    hash *= 1099511628211ull;
    hash ^= hash >> 29;
  }
  return hash;
}

bool SameSlots(const SlotPairings& a, const SlotPairings& b) {
  const size_t n = std::max(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (SlotAt(a, i) != SlotAt(b, i)) return false;
  }
  return true;
}

AssignmentSolver& ThreadSolver() {
  thread_local AssignmentSolver solver;
  return solver;
}

// A one-to-one problem over blobs: rows are left blobs, columns right blobs,
// each candidate one pairing. Remembers which pairing each candidate is.
struct BlobProblem {
  AssignmentProblem problem;
  std::vector<int> row_left;                                   // left blob of each row
  std::vector<std::vector<std::pair<int, int>>> row_pairings;  // (right blob, pairing) per row

  int PairingOf(int row, int right) const {
    for (const auto& [r, p] : row_pairings[row]) {
      if (r == right) return p;
    }
    return kDummy;
  }
};

// Builds the problem over the pairings whose blobs are both free; cost(p)
// is the proxy for adding that pairing as a new object. Rows keep the miss
// option at cost 0 (no new object).
template <typename Cost>
BlobProblem MakeBlobProblem(const FramePairings& frame, const std::vector<char>& left_used,
                            const std::vector<char>& right_used, Cost cost) {
  BlobProblem blob;
  int last_left = -1;
  for (int p = 0; p < static_cast<int>(frame.pairings.size()); ++p) {
    const Pairing& pairing = frame.pairings[p];
    if (left_used[pairing.left] || right_used[pairing.right]) continue;
    if (pairing.left != last_left) {
      blob.row_left.push_back(pairing.left);
      blob.row_pairings.emplace_back();
      last_left = pairing.left;
    }
    blob.row_pairings.back().emplace_back(pairing.right, p);
  }
  blob.problem.Reset(static_cast<int>(blob.row_left.size()), static_cast<int>(frame.right.size()));
  for (int row = 0; row < static_cast<int>(blob.row_left.size()); ++row) {
    for (const auto& [right, p] : blob.row_pairings[row]) {
      blob.problem.AddCandidate(row, right, cost(frame.pairings[p]));
    }
    blob.problem.SetMissCost(row, 0.0);
  }
  return blob;
}

}  // namespace

OptimizerSettings OptimizerSettings::FromOptions(const ReconstructionOptions& options,
                                                 int num_slots) {
  OptimizerSettings settings;
  settings.num_slots = std::max(1, num_slots);
  settings.num_assignments = options.num_assignments;
  settings.num_recompositions = options.num_recompositions;
  settings.num_configurations = options.num_configurations;
  settings.num_initial_assignments = options.num_initial_assignments;
  settings.commit_delay = options.commit_delay;
  settings.blob_sharing = options.blob_sharing;
  settings.sharing_price = options.sharing_price;
  settings.pricing_rounds = options.pricing_rounds;
  return settings;
}

ConfigurationNode::ConfigurationNode(std::shared_ptr<const FramePairings> frame_in,
                                     std::atomic<int64_t>* counter_in)
    : frame(std::move(frame_in)), counter(counter_in) {
  counter->fetch_add(1, std::memory_order_relaxed);
}

ConfigurationNode::~ConfigurationNode() { counter->fetch_sub(1, std::memory_order_relaxed); }

struct JointOptimizer::Child {
  int parent = 0;      // index in beam_
  int order = 0;       // rank among the parent's children (tie-break)
  SlotPairings slots;  // X_t
  double cost = 0;     // cumulative
  uint64_t key = 0;    // hash of the state that decides future costs
};

JointOptimizer::JointOptimizer(CostParameters parameters, OptimizerSettings settings,
                               CommitCallback on_commit)
    : parameters_(parameters),
      settings_(settings),
      on_commit_(std::move(on_commit)),
      num_slots_(std::max(1, settings.num_slots)) {}

JointOptimizer::~JointOptimizer() { beam_.clear(); }

double JointOptimizer::BestCost() const { return beam_.empty() ? 0.0 : beam_.front()->cost; }

void JointOptimizer::AddFrame(FramePairings frame_in) {
  ST_CHECK(current_frame_ < 0 || frame_in.frame == current_frame_ + 1,
           "frames must be added in order");
  auto frame = std::make_shared<const FramePairings>(std::move(frame_in));
  current_frame_ = frame->frame;
  if (beam_.empty()) {
    next_commit_ = current_frame_;
    StartFirstFrame(frame);
  } else {
    ExpandFrame(frame);
  }
  peak_live_nodes_ = std::max(peak_live_nodes_, live_nodes_.load());
  CommitReadyFrames();
}

void JointOptimizer::SeedFirstFrame(SlotPairings slots) {
  ST_CHECK(current_frame_ < 0, "the first frame is seeded before it is added");
  seed_ = std::move(slots);
}

void JointOptimizer::Finish() {
  if (beam_.empty()) return;
  std::vector<std::shared_ptr<ConfigurationNode>> chain;
  for (std::shared_ptr<ConfigurationNode> node = beam_.front();
       node != nullptr && node->frame->frame >= next_commit_; node = node->parent) {
    chain.push_back(node);
  }
  beam_.clear();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) Commit(*it);
  next_commit_ = current_frame_ + 1;
}

void JointOptimizer::StartFirstFrame(const std::shared_ptr<const FramePairings>& frame) {
  const std::vector<char> none_left(frame->left.size(), 0), none_right(frame->right.size(), 0);
  // Paper: the K best one-to-one left-right assignments by epipolar cost. A
  // pairing's proxy is its f_E share minus the f_C1 it saves, linearized
  // around the expected object count, so that covering blobs pays off.
  int distinct_right = 0;
  {
    std::vector<char> seen(frame->right.size(), 0);
    for (const Pairing& p : frame->pairings) {
      if (!seen[p.right]) ++distinct_right;
      seen[p.right] = 1;
    }
  }
  int distinct_left = 0;
  for (size_t p = 0; p < frame->pairings.size(); ++p) {
    if (p == 0 || frame->pairings[p].left != frame->pairings[p - 1].left) ++distinct_left;
  }
  const double expected = std::max(1, std::min(distinct_left, distinct_right));
  const double blobs = std::max(1, frame->BlobCount());
  const double cover_gain = 2.0 * parameters_.beta1 * expected / blobs;
  const BlobProblem blob = MakeBlobProblem(*frame, none_left, none_right, [&](const Pairing& p) {
    return parameters_.alpha * p.cost - cover_gain;
  });
  std::vector<Child> children;
  if (!seed_.empty()) {
    Child child;
    child.slots = std::move(seed_);
    seed_.clear();
    if (static_cast<int>(child.slots.size()) < num_slots_) child.slots.resize(num_slots_, kDummy);
    for (int32_t p : child.slots) {
      ST_CHECK(p == kDummy || (p >= 0 && p < static_cast<int32_t>(frame->pairings.size())),
               "a seed names pairings of the first frame");
    }
    const FrameCost cost = EvaluateFrameCost(parameters_, *frame, child.slots, {});
    if (cost.feasible) {
      child.cost = cost.total;
      children.push_back(std::move(child));
    }
  }
  std::vector<Assignment> assignments;
  if (children.empty()) {
    if (blob.row_left.empty()) {
      assignments.push_back(Assignment{0.0, {}});
    } else {
      assignments = ThreadSolver().Rank(blob.problem, settings_.num_initial_assignments);
    }
  }
  for (size_t k = 0; k < assignments.size(); ++k) {
    Child child;
    child.order = static_cast<int>(k);
    child.slots.assign(num_slots_, kDummy);
    size_t next_slot = 0;
    for (size_t row = 0; row < assignments[k].row_to_col.size(); ++row) {
      const int right = assignments[k].row_to_col[row];
      if (right < 0) continue;
      if (next_slot >= child.slots.size()) child.slots.push_back(kDummy);
      child.slots[next_slot++] = blob.PairingOf(static_cast<int>(row), right);
    }
    const FrameCost cost = EvaluateFrameCost(parameters_, *frame, child.slots, {});
    if (!cost.feasible) continue;
    child.cost = cost.total;
    children.push_back(std::move(child));
  }
  std::vector<std::vector<Child>> per_parent(1);
  per_parent[0] = std::move(children);
  SelectBeam(std::move(per_parent), frame);
}

void JointOptimizer::ExpandFrame(const std::shared_ptr<const FramePairings>& frame) {
  const std::vector<std::shared_ptr<ConfigurationNode>>& parents = beam_;
  const HistoryCandidates candidates(parents, *frame, parameters_.model,
                                     parameters_.kinetic_threshold);
  std::vector<std::vector<Child>> children(parents.size());
  tbb::parallel_for(size_t(0), parents.size(), [&](size_t i) {
    ExpandParent(*parents[i], *frame, candidates, &children[i]);
    for (Child& child : children[i]) child.parent = static_cast<int>(i);
  });
  SelectBeam(std::move(children), frame);
}

void JointOptimizer::ExpandParent(const ConfigurationNode& parent, const FramePairings& frame,
                                  const HistoryCandidates& history_candidates,
                                  std::vector<Child>* children) const {
  const CostParameters& cp = parameters_;
  const KineticModel model = cp.model;
  const ConfigurationNode* grand = parent.parent.get();
  const bool smooth = KineticHistory(model) == 2;

  // Step 1: present objects -> pairings, by alpha rho + gamma f_k; a row
  // that takes its miss option becomes O and pays the switch penalty.
  std::vector<int> row_slot;
  std::vector<const HistoryCandidates::Entry*> row_entry;
  for (size_t s = 0; s < parent.slots.size(); ++s) {
    const int32_t previous = parent.slots[s];
    if (previous == kDummy) continue;
    const int32_t older = smooth && grand != nullptr ? SlotAt(grand->slots, s) : kDummy;
    row_slot.push_back(static_cast<int>(s));
    row_entry.push_back(&history_candidates.Find(previous, older));
  }
  const int rows = static_cast<int>(row_slot.size());
  struct Candidate {
    int row, pairing;
    double cost;
  };
  std::vector<Candidate> candidates;
  for (int r = 0; r < rows; ++r) {
    for (const auto& [p, deviation] : row_entry[r]->near) {
      candidates.push_back({r, p, cp.alpha * frame.pairings[p].cost + cp.gamma * deviation});
    }
  }
  // Objects choose pairings independently, so the plain assignment happily
  // puts two objects on one blob. Blob prices (a Lagrangian relaxation of
  // the blob constraints) steer the proposals towards explaining each blob
  // once; the exact cost (f_C2) still judges every child.
  const size_t left_count = frame.left.size();
  std::vector<double> price(left_count + frame.right.size(), 0.0);
  AssignmentProblem problem;
  const auto build = [&] {
    problem.Reset(rows, static_cast<int>(frame.pairings.size()));
    for (const Candidate& c : candidates) {
      const Pairing& pairing = frame.pairings[c.pairing];
      problem.AddCandidate(c.row, c.pairing,
                           c.cost + price[pairing.left] + price[left_count + pairing.right]);
    }
    for (int r = 0; r < rows; ++r) problem.SetMissCost(r, cp.gamma * cp.switch_penalty);
  };
  const double price_step = settings_.sharing_price * cp.gamma * cp.switch_penalty;
  std::vector<int> uses(price.size());
  for (int round = 0; rows > 0 && price_step > 0 && round < settings_.pricing_rounds; ++round) {
    build();
    const std::optional<Assignment> best = ThreadSolver().Solve(problem);
    if (!best) break;
    std::fill(uses.begin(), uses.end(), 0);
    for (int p : best->row_to_col) {
      if (p < 0) continue;
      ++uses[frame.pairings[p].left];
      ++uses[left_count + frame.pairings[p].right];
    }
    bool conflict = false;
    for (size_t b = 0; b < uses.size(); ++b) {
      if (uses[b] <= 1) continue;
      const bool merged =
          b < left_count ? frame.left[b].merged : frame.right[b - left_count].merged;
      if (merged && settings_.blob_sharing != BlobSharing::kNone) continue;
      price[b] += price_step;
      conflict = true;
    }
    if (!conflict) break;
  }
  build();
  std::vector<Assignment> assignments;
  if (rows == 0) {
    assignments.push_back(Assignment{0.0, {}});
  } else {
    assignments = ThreadSolver().Rank(problem, settings_.num_assignments);
  }

  std::vector<int32_t> distinct;
  std::vector<int> noc(price.size());
  const size_t base_size = std::max(static_cast<size_t>(num_slots_), parent.slots.size());
  const double blobs = std::max(1, frame.BlobCount());
  int order = 0;
  for (const Assignment& assignment : assignments) {
    SlotPairings base(base_size, kDummy);
    std::vector<char> left_used(frame.left.size(), 0), right_used(frame.right.size(), 0);
    int present = 0;
    double rho_sum = 0, deviation_sum = 0;
    for (int r = 0; r < rows; ++r) {
      const int p = assignment.row_to_col[r];
      if (p < 0) continue;
      base[row_slot[r]] = p;
      left_used[frame.pairings[p].left] = 1;
      right_used[frame.pairings[p].right] = 1;
      ++present;
      rho_sum += frame.pairings[p].cost;
      for (const auto& [q, deviation] : row_entry[r]->near) {
        if (q == p) deviation_sum += deviation;
      }
    }
    if (!SharingAllowed(settings_.blob_sharing, frame, base)) continue;
    // f_C of the base: NOC per blob over its distinct pairings.
    distinct.clear();
    for (int32_t p : base) {
      if (p != kDummy) distinct.push_back(p);
    }
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::fill(noc.begin(), noc.end(), 0);
    for (int32_t p : distinct) {
      ++noc[frame.pairings[p].left];
      ++noc[left_count + frame.pairings[p].right];
    }
    int without = 0, extra = 0;
    for (int count : noc) {
      without += count == 0;
      extra += std::max(0, count - 1);
    }

    // Step 2: recompose with pairings of blobs no object explains, placed in
    // slots that are O at t-1 and t (so a new object never continues an old
    // trajectory). Proxy: the exact change of Delta E when adding one object.
    const double epipolar_now = present > 0 ? rho_sum / present : 0.0;
    const double kinetic_now =
        rows > 0 ? (deviation_sum + cp.switch_penalty * (rows - present)) / rows : 0.0;
    const double kinetic_scale = (present + 1.0) / (rows + 1.0);
    const double cover_gain = 2.0 * cp.beta1 * (present + 1.0) / blobs;
    const BlobProblem blob = MakeBlobProblem(frame, left_used, right_used, [&](const Pairing& p) {
      return cp.alpha * (p.cost - epipolar_now) +
             cp.gamma * (cp.switch_penalty - kinetic_now) * kinetic_scale - cover_gain;
    });
    std::vector<Assignment> recompositions;
    if (blob.row_left.empty()) {
      recompositions.push_back(Assignment{0.0, {}});
    } else {
      recompositions = ThreadSolver().Rank(blob.problem, settings_.num_recompositions);
    }
    for (const Assignment& recomposition : recompositions) {
      Child child;
      child.slots = base;
      size_t free_slot = 0;
      int added = 0;
      double added_rho = 0;
      for (size_t row = 0; row < recomposition.row_to_col.size(); ++row) {
        const int right = recomposition.row_to_col[row];
        if (right < 0) continue;
        while (free_slot < child.slots.size() &&
               (child.slots[free_slot] != kDummy || SlotAt(parent.slots, free_slot) != kDummy)) {
          ++free_slot;
        }
        if (free_slot >= child.slots.size()) child.slots.resize(free_slot + 1, kDummy);
        const int pairing = blob.PairingOf(static_cast<int>(row), right);
        child.slots[free_slot] = pairing;
        ++added;
        added_rho += frame.pairings[pairing].cost;
      }
      // Delta E(X_t) from the parts: every pairing passed eps_e and every
      // kept object eps_k (its candidates are gated), so the child is
      // feasible; each added object covers two blobs no one explained, and
      // is a visibility switch.
      const int objects = present + added;
      const int active = rows + added;
      double total = 0;
      if (objects > 0) total += cp.alpha * (rho_sum + added_rho) / objects;
      total += (cp.beta1 * (without - 2 * added) + cp.beta2 * extra) / blobs;
      if (active > 0) {
        total += cp.gamma * (deviation_sum + cp.switch_penalty * (rows - present + added)) / active;
      }
      child.cost = parent.cost + total;
      child.order = order++;
      children->push_back(std::move(child));
    }
  }
}

void JointOptimizer::SelectBeam(std::vector<std::vector<Child>> children_per_parent,
                                const std::shared_ptr<const FramePairings>& frame) {
  const bool smooth = KineticHistory(parameters_.model) == 2;
  std::vector<uint64_t> parent_hash(beam_.size());
  for (size_t i = 0; i < beam_.size(); ++i) parent_hash[i] = HashSlots(beam_[i]->slots);

  std::vector<Child*> all;
  for (std::vector<Child>& children : children_per_parent) {
    for (Child& child : children) {
      child.key = HashSlots(child.slots);
      if (smooth && !beam_.empty()) child.key = child.key * 31 + parent_hash[child.parent];
      all.push_back(&child);
    }
  }
  std::sort(all.begin(), all.end(), [](const Child* a, const Child* b) {
    if (a->cost != b->cost) return a->cost < b->cost;
    if (a->parent != b->parent) return a->parent < b->parent;
    return a->order < b->order;
  });

  // Two configurations that agree on the state the future costs depend on
  // (X_t, plus X_{t-1} for J = 2) have the same futures: keep the cheaper.
  std::unordered_map<uint64_t, std::vector<const Child*>> seen;
  std::vector<std::shared_ptr<ConfigurationNode>> next;
  for (const Child* child : all) {
    if (static_cast<int>(next.size()) >= settings_.num_configurations) break;
    std::vector<const Child*>& same_key = seen[child->key];
    bool duplicate = false;
    for (const Child* other : same_key) {
      if (SameSlots(other->slots, child->slots) &&
          (!smooth || beam_.empty() ||
           SameSlots(beam_[other->parent]->slots, beam_[child->parent]->slots))) {
        duplicate = true;
        break;
      }
    }
    if (duplicate) continue;
    same_key.push_back(child);
    auto node = std::make_shared<ConfigurationNode>(frame, &live_nodes_);
    if (!beam_.empty()) node->parent = beam_[child->parent];
    node->slots = child->slots;
    node->cost = child->cost;
    num_slots_ = std::max(num_slots_, static_cast<int>(node->slots.size()));
    next.push_back(std::move(node));
  }
  ST_CHECK(!next.empty(), "every frame keeps at least one configuration");
  beam_ = std::move(next);
}

void JointOptimizer::CommitReadyFrames() {
  // The newest frame stays open: the next frame's kinetic terms need its parent.
  while (next_commit_ < current_frame_) {
    const int64_t depth = current_frame_ - next_commit_;
    auto ancestor = [depth](std::shared_ptr<ConfigurationNode> node) {
      for (int64_t d = 0; d < depth; ++d) node = node->parent;
      return node;
    };
    const std::shared_ptr<ConfigurationNode> best_ancestor = ancestor(beam_.front());
    bool agree = true;
    for (size_t i = 1; i < beam_.size() && agree; ++i) agree = ancestor(beam_[i]) == best_ancestor;
    if (!agree) {
      if (depth < settings_.commit_delay) break;
      // N-scan pruning: only descendants of the best configuration's ancestor survive.
      std::vector<std::shared_ptr<ConfigurationNode>> kept;
      for (const auto& node : beam_) {
        if (ancestor(node) == best_ancestor) kept.push_back(node);
      }
      beam_ = std::move(kept);
      ++forced_commits_;
    }
    Commit(best_ancestor);
    ++next_commit_;
  }
}

void JointOptimizer::Commit(const std::shared_ptr<ConfigurationNode>& node) {
  if (on_commit_) on_commit_(node->frame, node->slots);
  // Older history is no longer needed: free it.
  node->parent.reset();
}

}  // namespace swarmtrack
