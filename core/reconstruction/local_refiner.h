#pragma once

#include "core/reconstruction/cost_terms.h"
#include "core/reconstruction/frame_pairings.h"
#include "core/reconstruction/reconstruction_options.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <memory>
#include <vector>

namespace swarmtrack {

// How the committed configurations are refined before they are emitted.
struct RefinerSettings {
  int depth = 3;  // frames revisited per incoming frame; 0 = no refinement
  int hold = 8;   // frames kept after their last revisit, so short tracks can be removed whole
  BlobSharing blob_sharing = BlobSharing::kAny;  // the sharing rule every move keeps

  static RefinerSettings FromOptions(const ReconstructionOptions& options);
};

// Lowers the paper's total cost E(X_{1:T}) = sum_t Delta E(X_t) of the
// committed configurations by local moves, on a short window of frames
// before they are emitted. The beam of configurations holds one global
// ranking, so it cannot keep the independent ambiguities of many objects;
// these moves fix them one at a time, each accepted only when it lowers the
// exact total cost (same objective, better optimum):
//   - point move: one object takes another pairing at one frame (a pairing
//     that shares a blob with its own, nothing, or, where it is absent, a
//     pairing near its kinetic neighbour);
//   - blob exchange: two objects exchange their blobs in one view, at one
//     frame or over a run of frames (two objects close in one image often
//     trade blobs there for a few frames, and undoing one frame of it alone
//     does not pay);
//   - tail swap: two slots exchange everything from a frame on (an identity
//     switch undone, or a track end linked to a birth next to it);
//   - birth extension: a track is extended back, frame by frame, to the
//     pairings its motion predicts, the tracks holding those pairings' blobs
//     are shortened (cut, if they go on), and births next to the blobs this
//     frees are extended with it; an extended birth next to the end of
//     another track continues that track; the number of frames that lowers
//     the total most is kept (the first frames' epipolar-only ambiguities:
//     two ghosts holding two objects' crossed blobs until the true tracks
//     are born, which pays only when the ghosts are removed whole; and two
//     tracks that end on each other's blobs and are born again).
// Later frames keep arriving in the optimizer's slot numbering; a slot
// permutation carries the tail swaps over to them. Frames are emitted in
// order, each once no move can change it any more, so memory stays bounded
// by the window. Deterministic: moves are tried in a fixed order.
class LocalRefiner {
 public:
  // Receives each frame once, in order, with its final slots.
  using EmitCallback = std::function<void(const FramePairings& frame, const SlotPairings& slots)>;

  LocalRefiner(CostParameters parameters, RefinerSettings settings, EmitCallback on_emit);
  ~LocalRefiner();
  LocalRefiner(const LocalRefiner&) = delete;
  LocalRefiner& operator=(const LocalRefiner&) = delete;

  // The next committed frame (consecutive), slots numbered as the optimizer numbers them.
  void Push(std::shared_ptr<const FramePairings> frame, const SlotPairings& slots);
  // Refines what is left (the last frames have no future) and emits it.
  void Finish();

  int64_t AcceptedMoves() const { return accepted_moves_; }
  // Total cost removed by the accepted moves.
  double CostReduction() const { return cost_reduction_; }
  // Frames held right now (the memory-boundedness probe).
  int64_t BufferedFrames() const { return static_cast<int64_t>(frames_.size()); }

  // The exact total cost of the frames in the window that have not been
  // emitted (for tests: equal to the sum of EvaluateFrameCost over them).
  double WindowCost() const;

 private:
  struct FrameState;
  struct Change {
    int64_t frame;
    int slot;
    int32_t pairing;
  };

  // The frame's state, or null outside the window.
  FrameState* At(int64_t frame) const {
    const uint64_t offset = static_cast<uint64_t>(frame - first_frame_);
    return offset < frames_.size() ? frames_[offset].get() : nullptr;
  }
  void GrowSlots(int num_slots);
  void SetSlot(FrameState* state, int slot, int32_t pairing);
  bool RefreshKinetic(int64_t frame, int slot);
  double FrameTotal(const FrameState& state) const;
  bool Predict(int64_t frame, int slot, KineticPosition* predicted) const;
  bool SharingOk(const FrameState& state, int32_t pairing) const;
  bool TryChanges(std::initializer_list<Change> changes) {
    return TryChanges(changes.begin(), changes.size());
  }
  bool TryChanges(const Change* changes, size_t count);
  bool ApplyChanges(const Change* changes, size_t count, bool require_gain, double* gain);
  void Revert(const Change* changes, size_t count, const std::vector<int32_t>& old);
  void Rollback(size_t mark);
  // Keeps a compound move whose parts were tried with journaling on.
  void AcceptCompoundMove(double gain);
  double RangeTotal(int64_t first, int64_t last) const;
  bool SlotMoves(int64_t frame, int slot);
  bool TryDeleteTrack(int64_t frame, int slot);
  bool TryViewExchanges(int64_t frame, int a, int b, bool left_view, int step);
  bool ExtendBirth(int64_t frame, int slot);
  bool BirthStep(int64_t frame, int slot, std::vector<int>* group, std::vector<int>* shortened);
  void SwapTails(int64_t frame, int a, int b);
  bool ExchangeTails(int64_t frame, int a, int b);
  bool LinkExtendedBirth(int64_t frame, int slot);
  bool TryTailSwap(int64_t frame, int a, int b);
  void RefineFrame(int64_t frame, bool swaps, bool points);
  void PointMoves(int64_t frame);
  void TailSwaps(int64_t frame);
  void EmitUpTo(int64_t frame);

  CostParameters parameters_;
  RefinerSettings settings_;
  EmitCallback on_emit_;
  std::deque<std::unique_ptr<FrameState>> frames_;  // oldest first; 2 emitted ones as context
  int64_t first_frame_ = 0;                         // frame number of frames_.front()
  int64_t next_emit_ = 0;                           // oldest frame not emitted yet
  int64_t pushed_ = 0;                              // frames pushed so far
  int num_slots_ = 0;
  std::vector<int> source_of_;  // optimizer slot that feeds each of our slots
  int64_t point_limit_ = 0;     // newest frame point moves may change
  bool journaling_ = false;     // record accepted moves (inside a compound move)
  // Per move: its slots' previous pairings, then {-1, 0, count}; per tail
  // swap: {frame, a, b}, then {kTailSwapRecord, 0, 0}.
  std::vector<Change> journal_;
  std::vector<double> journal_gain_;          // per journaled move: the cost it removed
  std::vector<std::pair<double, int>> near_;  // scratch: fill candidates
  std::vector<int32_t> old_scratch_;          // scratch: pairings before a move
  std::vector<Change> exchange_scratch_;      // scratch: a view exchange's changes
  int64_t accepted_moves_ = 0;
  double cost_reduction_ = 0;
};

}  // namespace swarmtrack
