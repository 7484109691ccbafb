#include "core/reconstruction/local_refiner.h"

#include "core/base/error.h"
#include "core/reconstruction/pairing_index.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace swarmtrack {
namespace {

// Moves must lower the total by more than rounding noise.
constexpr double kMinGain = 1e-9;
// Pairings tried per absent object near its neighbour, nearest first.
constexpr int kMaxFillCandidates = 4;

// Journal marker of a tail swap; the entry before it is {frame, a, b}.
constexpr int64_t kTailSwapRecord = -2;

enum KineticState : uint8_t { kInactive = 0, kSwitching = 1, kContinuing = 2 };

}  // namespace

RefinerSettings RefinerSettings::FromOptions(const ReconstructionOptions& options) {
  RefinerSettings settings;
  settings.depth = options.refine_depth;
  settings.hold = options.refine_hold;
  settings.blob_sharing = options.blob_sharing;
  return settings;
}

// One frame of the window with the aggregates of its cost Delta E(X_t), kept
// up to date by every change so that a move costs O(1) to evaluate.
struct LocalRefiner::FrameState {
  std::shared_ptr<const FramePairings> frame;
  std::unique_ptr<PairingIndex> index;  // kinetic positions, near queries
  std::vector<int> left_begin;          // pairings of left blob l: [left_begin[l], left_begin[l+1])
  std::vector<int> right_begin;         // CSR of the pairings per right blob ...
  std::vector<int> right_pairings;      // ... into this list
  bool has_previous = false;            // not the first frame of the recording

  SlotPairings slots;          // X_t in our slot numbering, num_slots_ long
  std::vector<int> use;        // per pairing: slots using it
  std::vector<int> user_slot;  // per pairing: one slot using it, -1 when none
  std::vector<int> noc;        // per blob (left, then right): distinct pairings in use
  std::vector<int> users;      // per blob: slots using it (the sharing rule)
  int present = 0;             // objects present
  double epipolar_sum = 0;     // sum of rho over present objects
  int without = 0;             // blobs with NOC = 0
  int extra = 0;               // sum over blobs of NOC - 1 where NOC > 1

  std::vector<uint8_t> kinetic_state;  // per slot: KineticState at this frame
  std::vector<double> deviation;       // per slot: f_k when continuing
  double deviation_sum = 0;            // over continuing objects (U_t)
  int active = 0;                      // |N*_{t-1} u N*_t|
  int switching = 0;                   // |V_t|

  int Blob(const Pairing& pairing, bool right) const {
    return right ? static_cast<int>(frame->left.size()) + pairing.right : pairing.left;
  }
  // The pairing of (left, right), or kDummy.
  int32_t Find(int left, int right) const {
    for (int p = left_begin[left]; p < left_begin[left + 1]; ++p) {
      if (frame->pairings[p].right == right) return p;
    }
    return kDummy;
  }
};

LocalRefiner::LocalRefiner(CostParameters parameters, RefinerSettings settings,
                           EmitCallback on_emit)
    : parameters_(parameters), settings_(settings), on_emit_(std::move(on_emit)) {}

LocalRefiner::~LocalRefiner() = default;

void LocalRefiner::GrowSlots(int num_slots) {
  if (num_slots <= num_slots_) return;
  // New optimizer slots map to the same new numbers: the permutation stays one.
  for (int s = num_slots_; s < num_slots; ++s) source_of_.push_back(s);
  num_slots_ = num_slots;
  for (const std::unique_ptr<FrameState>& state : frames_) {
    state->slots.resize(num_slots_, kDummy);
    state->kinetic_state.resize(num_slots_, kInactive);
    state->deviation.resize(num_slots_, 0.0);
  }
}

void LocalRefiner::SetSlot(FrameState* state, int slot, int32_t pairing) {
  const int32_t old = state->slots[slot];
  if (old == pairing) return;
  const auto noc_change = [state](int blob, int delta) {
    const int before = state->noc[blob], after = before + delta;
    state->without += (after == 0) - (before == 0);
    state->extra += std::max(0, after - 1) - std::max(0, before - 1);
    state->noc[blob] = after;
  };
  const std::vector<Pairing>& pairings = state->frame->pairings;
  if (old != kDummy) {
    const Pairing& p = pairings[old];
    --state->present;
    state->epipolar_sum = state->present > 0 ? state->epipolar_sum - p.cost : 0.0;
    --state->users[state->Blob(p, false)];
    --state->users[state->Blob(p, true)];
    if (--state->use[old] == 0) {
      noc_change(state->Blob(p, false), -1);
      noc_change(state->Blob(p, true), -1);
    }
  }
  state->slots[slot] = pairing;
  if (old != kDummy && state->user_slot[old] == slot) {
    state->user_slot[old] = -1;
    if (state->use[old] > 0) {
      for (int s = 0; s < num_slots_; ++s) {
        if (state->slots[s] == old) {
          state->user_slot[old] = s;
          break;
        }
      }
    }
  }
  if (pairing != kDummy) {
    const Pairing& p = pairings[pairing];
    ++state->present;
    state->epipolar_sum += p.cost;
    ++state->users[state->Blob(p, false)];
    ++state->users[state->Blob(p, true)];
    if (state->use[pairing]++ == 0) {
      noc_change(state->Blob(p, false), 1);
      noc_change(state->Blob(p, true), 1);
    }
    if (state->user_slot[pairing] < 0) state->user_slot[pairing] = slot;
  }
}

// Recomputes one object's share of f_K at a frame, as KineticTerm does;
// false when it breaks the kinetic gate.
bool LocalRefiner::RefreshKinetic(int64_t frame, int slot) {
  FrameState* state = At(frame);
  if (state == nullptr || !state->has_previous) return true;
  const FrameState* previous = At(frame - 1);
  ST_CHECK(previous != nullptr, "the refiner keeps the frames kinetic terms need");
  if (state->kinetic_state[slot] != kInactive) --state->active;
  if (state->kinetic_state[slot] == kSwitching) --state->switching;
  if (state->kinetic_state[slot] == kContinuing) {
    state->deviation_sum = state->active > 0 ? state->deviation_sum - state->deviation[slot] : 0.0;
  }
  const int32_t now = state->slots[slot], before = previous->slots[slot];
  state->deviation[slot] = 0;
  if (now == kDummy && before == kDummy) {
    state->kinetic_state[slot] = kInactive;
    return true;
  }
  ++state->active;
  if (now == kDummy || before == kDummy) {
    state->kinetic_state[slot] = kSwitching;
    ++state->switching;
    return true;
  }
  const KineticModel model = parameters_.model;
  const KineticPosition& current = state->index->position(now);
  const KineticPosition& last = previous->index->position(before);
  int available = 1;
  KineticPosition older = last;
  const FrameState* before_previous = previous->has_previous ? At(frame - 2) : nullptr;
  if (before_previous != nullptr && before_previous->slots[slot] != kDummy) {
    available = 2;
    older = before_previous->index->position(before_previous->slots[slot]);
  }
  const double deviation = KineticDeviation(model, available, current, last, older);
  state->kinetic_state[slot] = kContinuing;
  state->deviation[slot] = deviation;
  state->deviation_sum += deviation;
  return !(deviation > parameters_.kinetic_threshold);
}

double LocalRefiner::FrameTotal(const FrameState& state) const {
  const CostParameters& cp = parameters_;
  double total = 0;
  if (state.present > 0) total += cp.alpha * state.epipolar_sum / state.present;
  const int blobs = state.frame->BlobCount();
  if (blobs > 0) {
    total += (cp.beta1 * state.without + cp.beta2 * state.extra) / static_cast<double>(blobs);
  }
  if (state.has_previous && state.active > 0) {
    total += cp.gamma * (state.deviation_sum + cp.switch_penalty * state.switching) / state.active;
  }
  return total;
}

double LocalRefiner::WindowCost() const {
  double total = 0;
  for (int64_t f = next_emit_; At(f) != nullptr; ++f) total += FrameTotal(*At(f));
  return total;
}

// The kinetic model's prediction for `slot` at `frame` from the frames before.
bool LocalRefiner::Predict(int64_t frame, int slot, KineticPosition* predicted) const {
  const FrameState* previous = At(frame - 1);
  if (previous == nullptr || previous->slots[slot] == kDummy) return false;
  *predicted = previous->index->position(previous->slots[slot]);
  const FrameState* older = previous->has_previous ? At(frame - 2) : nullptr;
  if (KineticHistory(parameters_.model) == 2 && older != nullptr && older->slots[slot] != kDummy) {
    *predicted = 2.0 * *predicted - older->index->position(older->slots[slot]);
  }
  return true;
}

// Whether the sharing rule allows `pairing` as it is used now.
bool LocalRefiner::SharingOk(const FrameState& state, int32_t pairing) const {
  if (settings_.blob_sharing == BlobSharing::kAny || pairing == kDummy) return true;
  const Pairing& p = state.frame->pairings[pairing];
  for (const bool right : {false, true}) {
    const int users = state.users[state.Blob(p, right)];
    if (users <= 1) continue;
    const Detection& blob = right ? state.frame->right[p.right] : state.frame->left[p.left];
    if (settings_.blob_sharing == BlobSharing::kNone || users > 2 || !blob.merged) return false;
  }
  return true;
}

bool LocalRefiner::TryChanges(const Change* changes, size_t count) {
  double gain = 0;
  return ApplyChanges(changes, count, true, &gain);
}

// Applies `changes` when they keep the gates and, if `require_gain`, lower
// the total; sets *gain to the cost they remove.
bool LocalRefiner::ApplyChanges(const Change* changes, size_t count, bool require_gain,
                                double* gain) {
  // Delta E(X_f) changes at f (f_E, f_C, f_K) and f_K at f + 1 and f + 2.
  int64_t lo = changes[0].frame, hi = lo;
  for (const Change* change = changes; change != changes + count; ++change) {
    lo = std::min(lo, change->frame);
    hi = std::max(hi, change->frame);
  }
  hi += 2;
  double before = 0;
  for (int64_t f = lo; f <= hi && At(f) != nullptr; ++f) before += FrameTotal(*At(f));
  std::vector<int32_t>& old = old_scratch_;
  old.resize(count);
  for (size_t i = 0; i < count; ++i) {
    FrameState* state = At(changes[i].frame);
    old[i] = state->slots[changes[i].slot];
    SetSlot(state, changes[i].slot, changes[i].pairing);
  }
  bool ok = true;
  for (const Change* change = changes; change != changes + count; ++change) {
    ok = SharingOk(*At(change->frame), change->pairing) && ok;
    for (int64_t f = change->frame; f <= change->frame + 2; ++f) {
      ok = RefreshKinetic(f, change->slot) && ok;
    }
  }
  double after = 0;
  for (int64_t f = lo; f <= hi && At(f) != nullptr; ++f) after += FrameTotal(*At(f));
  *gain = before - after;
  if (ok && (!require_gain || after < before - kMinGain)) {
    ++accepted_moves_;
    cost_reduction_ += before - after;
    if (journaling_) {
      for (size_t i = 0; i < count; ++i) {
        journal_.push_back({changes[i].frame, changes[i].slot, old[i]});
      }
      journal_.push_back({-1, 0, static_cast<int32_t>(count)});
      journal_gain_.push_back(before - after);
    }
    return true;
  }
  Revert(changes, count, old);
  return false;
}

void LocalRefiner::Revert(const Change* changes, size_t count, const std::vector<int32_t>& old) {
  for (size_t i = count; i-- > 0;) SetSlot(At(changes[i].frame), changes[i].slot, old[i]);
  for (const Change* change = changes; change != changes + count; ++change) {
    for (int64_t f = change->frame; f <= change->frame + 2; ++f) RefreshKinetic(f, change->slot);
  }
}

void LocalRefiner::AcceptCompoundMove(double gain) {
  ++accepted_moves_;
  cost_reduction_ += gain;
  // Its parts' journal is needed only by an enclosing compound move.
  if (!journaling_) {
    journal_.clear();
    journal_gain_.clear();
  }
}

// Undoes the moves journaled after `mark`, newest first.
void LocalRefiner::Rollback(size_t mark) {
  while (journal_.size() > mark) {
    if (journal_.back().frame == kTailSwapRecord) {
      journal_.pop_back();
      const Change swap = journal_.back();
      journal_.pop_back();
      ExchangeTails(swap.frame, swap.slot, swap.pairing);
      --accepted_moves_;
      cost_reduction_ -= journal_gain_.back();
      journal_gain_.pop_back();
      continue;
    }
    const size_t count = static_cast<size_t>(journal_.back().pairing);
    journal_.pop_back();
    std::vector<Change> changes(journal_.end() - count, journal_.end());
    journal_.resize(journal_.size() - count);
    std::vector<int32_t> old(count);
    for (size_t i = 0; i < count; ++i) {
      // Each entry holds the pairing before the move; the current one is in the slot.
      old[i] = changes[i].pairing;
      changes[i].pairing = At(changes[i].frame)->slots[changes[i].slot];
    }
    Revert(changes.data(), count, old);
    --accepted_moves_;
    cost_reduction_ -= journal_gain_.back();
    journal_gain_.pop_back();
  }
}

double LocalRefiner::RangeTotal(int64_t first, int64_t last) const {
  double total = 0;
  for (int64_t f = std::max(first, next_emit_); f <= last && At(f) != nullptr; ++f) {
    total += FrameTotal(*At(f));
  }
  return total;
}

// Exchanges slots a and b at every frame from `frame` on; only their f_K
// shares at frame and frame + 1 change (later ones move along).
void LocalRefiner::SwapTails(int64_t frame, int a, int b) {
  for (FrameState* state = At(frame); state != nullptr; state = At(++frame)) {
    const int32_t pa = state->slots[a], pb = state->slots[b];
    if (pa != pb) {
      if (pa != kDummy && state->user_slot[pa] == a) state->user_slot[pa] = b;
      if (pb != kDummy && state->user_slot[pb] == b) state->user_slot[pb] = a;
    }
    std::swap(state->slots[a], state->slots[b]);
    std::swap(state->kinetic_state[a], state->kinetic_state[b]);
    std::swap(state->deviation[a], state->deviation[b]);
  }
}

// Slots a and b exchange everything from `frame` on, with the optimizer
// slots that feed them.
bool LocalRefiner::ExchangeTails(int64_t frame, int a, int b) {
  SwapTails(frame, a, b);
  std::swap(source_of_[a], source_of_[b]);
  bool ok = true;
  for (int64_t f = frame; f <= frame + 1; ++f) {
    ok = RefreshKinetic(f, a) && ok;
    ok = RefreshKinetic(f, b) && ok;
  }
  return ok;
}

// During a birth extension: slot g, just extended to `frame`, continues the
// track of a slot that ends at frame - 1 next to it (nearest prediction),
// journaled; false when there is none.
bool LocalRefiner::LinkExtendedBirth(int64_t frame, int g) {
  const FrameState* state = At(frame);
  const FrameState* previous = At(frame - 1);
  if (previous == nullptr || frame - 1 < next_emit_ || !state->has_previous) return false;
  const KineticPosition& position = state->index->position(state->slots[g]);
  int best = -1;
  double best_distance = parameters_.kinetic_threshold;
  for (int u = 0; u < num_slots_; ++u) {
    if (u == g || previous->slots[u] == kDummy || state->slots[u] != kDummy) continue;
    KineticPosition predicted;
    if (!Predict(frame, u, &predicted)) continue;
    const double distance = KineticDistance(parameters_.model, position, predicted);
    if (distance <= best_distance) {
      best_distance = distance;
      best = u;
    }
  }
  if (best < 0) return false;
  const double before = RangeTotal(frame, frame + 1);
  if (!ExchangeTails(frame, best, g)) {
    ExchangeTails(frame, best, g);
    return false;
  }
  const double gain = before - RangeTotal(frame, frame + 1);
  ++accepted_moves_;
  cost_reduction_ += gain;
  journal_.push_back({frame, best, g});
  journal_.push_back({kTailSwapRecord, 0, 0});
  journal_gain_.push_back(gain);
  return true;
}

// A tail swap alone, or with the point moves of both objects at frame - 1
// and frame that it makes worthwhile (two objects crossing often swap
// identities and blobs at once).
bool LocalRefiner::TryTailSwap(int64_t frame, int a, int b) {
  const double before = RangeTotal(frame - 1, frame + 2);
  if (ExchangeTails(frame, a, b)) {
    const double swap_gain = before - RangeTotal(frame - 1, frame + 2);
    const size_t mark = journal_.size();
    const size_t gain_mark = journal_gain_.size();
    const bool was_journaling = journaling_;
    journaling_ = true;
    if (!(swap_gain > kMinGain)) {
      for (int64_t f = frame - 1; f <= std::min(frame, point_limit_); ++f) {
        if (f < next_emit_) continue;
        SlotMoves(f, a);
        SlotMoves(f, b);
      }
    }
    journaling_ = was_journaling;
    // The point moves may change frames beyond the swap's: their own gains count.
    double gain = swap_gain;
    for (size_t i = gain_mark; i < journal_gain_.size(); ++i) gain += journal_gain_[i];
    if (gain > kMinGain) {
      AcceptCompoundMove(swap_gain);
      return true;
    }
    Rollback(mark);
  }
  ExchangeTails(frame, a, b);
  return false;
}

void LocalRefiner::PointMoves(int64_t frame) {
  for (int s = 0; s < num_slots_; ++s) SlotMoves(frame, s);
}

bool LocalRefiner::SlotMoves(int64_t frame, int s) {
  FrameState* state = At(frame);
  const std::vector<Pairing>& pairings = state->frame->pairings;
  const double radius = parameters_.kinetic_threshold;
  const int32_t p = state->slots[s];
  KineticPosition predicted;
  const bool has_prediction = Predict(frame, s, &predicted);
  const FrameState* next = At(frame + 1);
  const bool continues = next != nullptr && next->slots[s] != kDummy;
  if (p == kDummy) {
    // Absent: try pairings near the object's prediction (a track end) or
    // near its next position (a birth one frame later).
    if (!has_prediction && !continues) return false;
    const KineticPosition center =
        has_prediction ? predicted : next->index->position(next->slots[s]);
    std::vector<std::pair<double, int>>& near = near_;
    near.clear();
    state->index->VisitNear(center, radius, [&](int q, double distance) {
      if (state->use[q] == 0) near.emplace_back(distance, q);
    });
    std::sort(near.begin(), near.end());
    if (near.size() > kMaxFillCandidates) near.resize(kMaxFillCandidates);
    for (const auto& [distance, q] : near) {
      if (TryChanges({{frame, s, q}})) return true;
    }
    return !has_prediction && ExtendBirth(frame, s);
  }
  // Dropping a point pays two visibility switches inside a track: only its
  // ends are worth trying.
  if ((!has_prediction || !continues) && TryChanges({{frame, s, kDummy}})) return true;
  if (!continues && TryDeleteTrack(frame, s)) return true;
  // A pairing beyond eps_k of the prediction breaks the kinetic gate.
  const auto reachable = [&](int32_t q) {
    return !has_prediction ||
           KineticDistance(parameters_.model, state->index->position(q), predicted) <= radius;
  };
  // Pairings that share a blob with p: the other blob replaced, alone or
  // exchanged with the object that uses it.
  const Pairing own = pairings[p];
  for (const bool keep_right : {false, true}) {
    const int begin = keep_right ? state->right_begin[own.right] : state->left_begin[own.left];
    const int end =
        keep_right ? state->right_begin[own.right + 1] : state->left_begin[own.left + 1];
    for (int i = begin; i < end; ++i) {
      const int32_t q = keep_right ? state->right_pairings[i] : i;
      if (q == p || !reachable(q)) continue;
      if (TryChanges({{frame, s, q}})) return true;
      // The object holding q's other blob takes p's blob instead.
      const Pairing& other = pairings[q];
      const int blob = keep_right ? other.left : other.right;
      const int b_begin = keep_right ? state->left_begin[blob] : state->right_begin[blob];
      const int b_end = keep_right ? state->left_begin[blob + 1] : state->right_begin[blob + 1];
      for (int j = b_begin; j < b_end; ++j) {
        const int32_t held = keep_right ? j : state->right_pairings[j];
        const int s2 = state->user_slot[held];
        if (held == q || s2 < 0 || s2 == s) continue;
        const Pairing& h = pairings[held];
        const int32_t swapped =
            keep_right ? state->Find(own.left, h.right) : state->Find(h.left, own.right);
        if (swapped == kDummy) continue;
        if (TryChanges({{frame, s, q}, {frame, s2, swapped}})) return true;
        // Two objects close in one view often trade blobs there for a few frames.
        if (TryViewExchanges(frame, s, s2, keep_right, +1)) return true;
        if (TryViewExchanges(frame, s, s2, keep_right, -1)) return true;
      }
    }
  }
  return false;
}

// Slots s and s2 exchange their blobs in one view (the left one if
// `left_view`) from `frame` on over two or more frames, forwards (step +1)
// or backwards (step -1), the shortest exchange that lowers the total first.
bool LocalRefiner::TryViewExchanges(int64_t frame, int s, int s2, bool left_view, int step) {
  std::vector<Change>& changes = exchange_scratch_;
  changes.clear();
  for (int64_t f = frame; f >= next_emit_ && f <= point_limit_; f += step) {
    const FrameState* state = At(f);
    if (state == nullptr) return false;
    const int32_t pa = state->slots[s], pb = state->slots[s2];
    if (pa == kDummy || pb == kDummy) return false;
    const Pairing& a = state->frame->pairings[pa];
    const Pairing& b = state->frame->pairings[pb];
    const int32_t na = left_view ? state->Find(b.left, a.right) : state->Find(a.left, b.right);
    const int32_t nb = left_view ? state->Find(a.left, b.right) : state->Find(b.left, a.right);
    if (na == kDummy || nb == kDummy) return false;
    changes.push_back({f, s, na});
    changes.push_back({f, s2, nb});
    if (f != frame && TryChanges(changes.data(), changes.size())) return true;
  }
  return false;
}

// Slot s is absent at `frame` and present from frame + 1: extends its birth
// back frame by frame (BirthStep), with the births next to the blobs each step
// frees, and keeps the number of steps that lowers the total most. Single
// steps rarely pay (a ghost's last frame costs about what the true track's
// first frame does); a ghost removed whole saves its visibility switches.
bool LocalRefiner::ExtendBirth(int64_t frame, int s) {
  const size_t mark = journal_.size();
  const bool was_journaling = journaling_;
  journaling_ = true;
  std::vector<int> group = {s}, extended, shortened;
  double total = 0, best = 0;
  size_t best_mark = mark;
  for (int64_t f = frame; f >= next_emit_ && At(f + 1) != nullptr && !group.empty(); --f) {
    const double before = RangeTotal(f, f + 2);
    extended.clear();
    for (size_t i = 0; i < group.size(); ++i) {  // BirthStep may append to group
      if (BirthStep(f, group[i], &group, &shortened)) extended.push_back(group[i]);
    }
    if (extended.empty()) break;
    // An extended birth next to the end of another track continues it.
    for (int g : extended) LinkExtendedBirth(f, g);
    total += RangeTotal(f, f + 2) - before;
    if (total < best - kMinGain) {
      best = total;
      best_mark = journal_.size();
    }
    // A slot that reached the end of an earlier piece of its track, or the
    // first frame of the recording, is extended as far as it goes.
    group.clear();
    const FrameState* previous = At(f)->has_previous ? At(f - 1) : nullptr;
    for (int g : extended) {
      if (previous != nullptr && previous->slots[g] == kDummy) group.push_back(g);
    }
  }
  Rollback(best_mark);
  journaling_ = was_journaling;
  if (best_mark == mark) return false;
  // The steps counted their own gains; inside a compound move that one counts.
  if (!was_journaling) AcceptCompoundMove(0.0);
  return true;
}

// One slot's step of a birth extension: g, absent at `frame` and present at
// frame + 1, takes the pairing near its backward prediction that raises the
// total least, with the tracks holding its blobs at `frame` shortened there
// (cut, if they go on); births at frame + 1 next to the blobs this frees join
// `group`.
bool LocalRefiner::BirthStep(int64_t frame, int g, std::vector<int>* group,
                             std::vector<int>* shortened) {
  ST_CHECK(journaling_, "birth steps are rolled back through the journal");
  FrameState* state = At(frame);
  const FrameState* next = At(frame + 1);
  if (state == nullptr || next == nullptr || state->slots[g] != kDummy ||
      next->slots[g] == kDummy) {
    return false;
  }
  // Backward smooth motion from frame + 1 and frame + 2, else the next position.
  KineticPosition center = next->index->position(next->slots[g]);
  const FrameState* after = At(frame + 2);
  if (KineticHistory(parameters_.model) == 2 && after != nullptr && after->slots[g] != kDummy) {
    center = 2.0 * center - after->index->position(after->slots[g]);
  }
  std::vector<std::pair<double, int>> near;
  state->index->VisitNear(center, parameters_.kinetic_threshold,
                          [&](int q, double distance) { near.emplace_back(distance, q); });
  std::sort(near.begin(), near.end());
  if (near.size() > kMaxFillCandidates) near.resize(kMaxFillCandidates);
  std::vector<Change> changes, best_changes;
  std::vector<int32_t> evicted, best_evicted;  // the shortened tracks' pairings
  double best_gain = -std::numeric_limits<double>::infinity();
  for (const auto& [distance, q] : near) {
    const Pairing& own = state->frame->pairings[q];
    changes.assign({{frame, g, q}});
    evicted.clear();
    bool blocked = false;
    for (int u = 0; u < num_slots_ && !blocked; ++u) {
      const int32_t held = state->slots[u];
      if (u == g || held == kDummy) continue;
      const Pairing& h = state->frame->pairings[held];
      if (h.left != own.left && h.right != own.right) continue;
      // The slots being extended keep what they hold.
      blocked = std::find(group->begin(), group->end(), u) != group->end();
      changes.push_back({frame, u, kDummy});
      evicted.push_back(held);
    }
    if (blocked) continue;
    const size_t mark = journal_.size();
    double gain = 0;
    if (!ApplyChanges(changes.data(), changes.size(), false, &gain)) continue;
    Rollback(mark);
    if (gain > best_gain) {
      best_gain = gain;
      best_changes = changes;
      best_evicted = evicted;
    }
  }
  if (best_changes.empty()) return false;
  double gain = 0;
  ApplyChanges(best_changes.data(), best_changes.size(), false, &gain);
  for (size_t i = 1; i < best_changes.size(); ++i) shortened->push_back(best_changes[i].slot);
  // The shortened tracks' other blobs are free now: a birth at frame + 1
  // next to one of their pairings may take it.
  const Pairing& own = state->frame->pairings[best_changes[0].pairing];
  for (const int32_t held : best_evicted) {
    const Pairing& h = state->frame->pairings[held];
    for (const bool right : {false, true}) {
      const int blob = right ? h.right : h.left;
      if (blob == (right ? own.right : own.left)) continue;
      const int begin = right ? state->right_begin[blob] : state->left_begin[blob];
      const int end = right ? state->right_begin[blob + 1] : state->left_begin[blob + 1];
      for (int i = begin; i < end; ++i) {
        const int32_t r = right ? state->right_pairings[i] : i;
        if (state->use[r] > 0) continue;
        next->index->VisitNear(
            state->index->position(r), parameters_.kinetic_threshold, [&](int p, double) {
              const int x = next->user_slot[p];
              if (x < 0 || state->slots[x] != kDummy) return;
              if (std::find(shortened->begin(), shortened->end(), x) == shortened->end() &&
                  std::find(group->begin(), group->end(), x) == group->end()) {
                group->push_back(x);
              }
            });
      }
    }
  }
  return true;
}

// A short track that ends at `frame` and lies wholly in the window, removed
// (a ghost made of wrong pairings).
bool LocalRefiner::TryDeleteTrack(int64_t frame, int s) {
  const FrameState* next = At(frame + 1);
  if (next != nullptr && next->slots[s] != kDummy) return false;
  std::vector<Change> changes;
  for (int64_t f = frame; f >= next_emit_; --f) {
    const FrameState* state = At(f);
    if (state->slots[s] == kDummy) return TryChanges(changes.data(), changes.size());
    changes.push_back({f, s, kDummy});
    const FrameState* previous = At(f - 1);
    if (previous == nullptr) return TryChanges(changes.data(), changes.size());  // first frame
  }
  return false;
}

void LocalRefiner::TailSwaps(int64_t frame) {
  const FrameState* state = At(frame);
  const double radius = parameters_.kinetic_threshold;
  std::vector<int> partners;
  for (int a = 0; a < num_slots_; ++a) {
    KineticPosition predicted;
    if (!Predict(frame, a, &predicted)) continue;
    partners.clear();
    state->index->VisitNear(predicted, radius, [&](int q, double) {
      const int b = state->user_slot[q];
      if (b >= 0 && b != a) partners.push_back(b);
    });
    std::sort(partners.begin(), partners.end());
    for (int b : partners) {
      if (TryTailSwap(frame, a, b)) break;
    }
  }
}

void LocalRefiner::RefineFrame(int64_t frame, bool swaps, bool points) {
  if (frame < next_emit_ || At(frame) == nullptr) return;
  if (swaps && At(frame)->has_previous) TailSwaps(frame);
  if (points) PointMoves(frame);
}

void LocalRefiner::Push(std::shared_ptr<const FramePairings> frame, const SlotPairings& slots) {
  GrowSlots(static_cast<int>(slots.size()));
  if (pushed_ == 0) {
    first_frame_ = frame->frame;
    next_emit_ = frame->frame;
  }
  ST_CHECK(frame->frame == first_frame_ + static_cast<int64_t>(frames_.size()),
           "frames must be pushed in order");
  auto owned = std::make_unique<FrameState>();
  FrameState& state = *owned;
  const FramePairings& f = *frame;
  state.frame = std::move(frame);
  state.has_previous = pushed_ > 0;
  state.index = std::make_unique<PairingIndex>(parameters_.model, f, parameters_.kinetic_threshold);
  const int pairing_count = static_cast<int>(f.pairings.size());
  state.left_begin.assign(f.left.size() + 1, 0);
  state.right_begin.assign(f.right.size() + 1, 0);
  for (const Pairing& p : f.pairings) {
    ++state.left_begin[p.left + 1];
    ++state.right_begin[p.right + 1];
  }
  for (size_t i = 0; i < f.left.size(); ++i) state.left_begin[i + 1] += state.left_begin[i];
  for (size_t i = 0; i < f.right.size(); ++i) state.right_begin[i + 1] += state.right_begin[i];
  state.right_pairings.resize(pairing_count);
  std::vector<int> fill(state.right_begin.begin(), state.right_begin.end() - 1);
  for (int p = 0; p < pairing_count; ++p) state.right_pairings[fill[f.pairings[p].right]++] = p;
  state.slots.assign(num_slots_, kDummy);
  state.use.assign(pairing_count, 0);
  state.user_slot.assign(pairing_count, -1);
  state.noc.assign(f.BlobCount(), 0);
  state.users.assign(f.BlobCount(), 0);
  state.without = f.BlobCount();
  state.kinetic_state.assign(num_slots_, kInactive);
  state.deviation.assign(num_slots_, 0.0);
  frames_.push_back(std::move(owned));
  ++pushed_;
  const int64_t newest = frames_.back()->frame->frame;
  for (int s = 0; s < num_slots_; ++s) {
    SetSlot(frames_.back().get(), s, SlotAt(slots, source_of_[s]));
    RefreshKinetic(newest, s);
  }
  // Point moves at t change f_K up to t + 2, tail swaps up to t + 1: both
  // must stay inside what is known.
  point_limit_ = newest - 2;
  for (int64_t t = newest - 1 - settings_.depth; t <= newest - 1; ++t) {
    RefineFrame(t, t >= newest - settings_.depth, t <= point_limit_);
  }
  EmitUpTo(newest - 1 - settings_.depth - settings_.hold);
}

void LocalRefiner::Finish() {
  if (frames_.empty()) return;
  const int64_t newest = frames_.back()->frame->frame;
  point_limit_ = newest;
  for (int64_t t = std::max(next_emit_, newest - 1 - settings_.depth); t <= newest; ++t) {
    RefineFrame(t, true, true);
  }
  EmitUpTo(newest + 1);
}

// Emits the frames before `end` and keeps the last two as kinetic context.
void LocalRefiner::EmitUpTo(int64_t end) {
  for (; next_emit_ < end; ++next_emit_) {
    const FrameState* state = At(next_emit_);
    if (state == nullptr) break;
    if (on_emit_) on_emit_(*state->frame, state->slots);
  }
  while (first_frame_ < next_emit_ - 2) {
    frames_.pop_front();
    ++first_frame_;
  }
}

}  // namespace swarmtrack
