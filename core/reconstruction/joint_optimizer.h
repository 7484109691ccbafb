#pragma once

#include "core/reconstruction/cost_terms.h"
#include "core/reconstruction/frame_pairings.h"
#include "core/reconstruction/reconstruction_options.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace swarmtrack {

class HistoryCandidates;

// The search settings of the optimizer (section "Cost function and
// optimization method" of the paper plus the N-scan commit).
struct OptimizerSettings {
  int num_slots = 1;                 // N (grows when a frame needs more)
  int num_assignments = 6;           // K
  int num_recompositions = 2;        // K'
  int num_configurations = 15;       // K~
  int num_initial_assignments = 40;  // K at the first frame
  int commit_delay = 10;             // L
  BlobSharing blob_sharing = BlobSharing::kAny;
  double sharing_price = 0.1;  // blob price step of the proposals, relative to gamma eta
  int pricing_rounds = 5;      // re-solves that raise the prices of shared blobs

  static OptimizerSettings FromOptions(const ReconstructionOptions& options, int num_slots);
};

// One configuration X_t in the history tree. Children point to their parent;
// the tree is shared by all configurations and a node lives as long as a
// kept configuration descends from it.
struct ConfigurationNode {
  ConfigurationNode(std::shared_ptr<const FramePairings> frame, std::atomic<int64_t>* counter);
  ~ConfigurationNode();
  ConfigurationNode(const ConfigurationNode&) = delete;
  ConfigurationNode& operator=(const ConfigurationNode&) = delete;

  std::shared_ptr<ConfigurationNode> parent;   // X_{t-1}; cut once frame t-1 is committed
  std::shared_ptr<const FramePairings> frame;  // the blobs and pairings of frame t
  SlotPairings slots;                          // X_t
  double cost = 0;                             // cumulative cost E(X_{1:t})
  std::atomic<int64_t>* counter;               // live-node count of the owning optimizer
};

// Joint stereo matching and tracking by configuration proposal and cost
// propagation over a beam of K~ configurations. Frames go in one at a time;
// a frame comes out (through the commit callback) as soon as every kept
// configuration descends from the same configuration at that frame, or at
// the latest commit_delay frames later, when the configurations not
// descending from the best one's ancestor are pruned (N-scan pruning).
// Memory is bounded by the beam, the delay and the frame size.
class JointOptimizer {
 public:
  // Called once per frame, in frame order, with the chosen configuration.
  using CommitCallback = std::function<void(const std::shared_ptr<const FramePairings>& frame,
                                            const SlotPairings& slots)>;

  JointOptimizer(CostParameters parameters, OptimizerSettings settings, CommitCallback on_commit);
  ~JointOptimizer();

  // Solves the next frame (frames must be consecutive).
  void AddFrame(FramePairings frame);
  // The first frame starts from `slots` (pairing indices of that frame)
  // instead of the K best epipolar assignments, unless they break a gate.
  // Call before the first AddFrame.
  void SeedFirstFrame(SlotPairings slots);
  // Commits every remaining frame along the best configuration.
  void Finish();

  int LiveConfigurations() const { return static_cast<int>(beam_.size()); }
  // ConfigurationNode objects alive right now (the memory-boundedness probe).
  int64_t LiveNodes() const { return live_nodes_.load(); }
  int64_t PeakLiveNodes() const { return peak_live_nodes_; }
  // Frames committed because the delay L ran out rather than by agreement.
  int64_t ForcedCommits() const { return forced_commits_; }
  int NumSlots() const { return num_slots_; }
  // Cost of the best configuration so far.
  double BestCost() const;

 private:
  struct Child;
  void StartFirstFrame(const std::shared_ptr<const FramePairings>& frame);
  void ExpandFrame(const std::shared_ptr<const FramePairings>& frame);
  void ExpandParent(const ConfigurationNode& parent, const FramePairings& frame,
                    const HistoryCandidates& history_candidates,
                    std::vector<Child>* children) const;
  void SelectBeam(std::vector<std::vector<Child>> children_per_parent,
                  const std::shared_ptr<const FramePairings>& frame);
  void CommitReadyFrames();
  void Commit(const std::shared_ptr<ConfigurationNode>& node);

  CostParameters parameters_;
  OptimizerSettings settings_;
  CommitCallback on_commit_;
  int num_slots_ = 1;
  int64_t current_frame_ = -1;                            // last frame added
  int64_t next_commit_ = 0;                               // oldest frame not yet committed
  std::atomic<int64_t> live_nodes_{0};                    // declared before the nodes it counts
  std::vector<std::shared_ptr<ConfigurationNode>> beam_;  // sorted by cost, best first
  int64_t peak_live_nodes_ = 0;
  int64_t forced_commits_ = 0;
  SlotPairings seed_;  // SeedFirstFrame's configuration, empty when none
};

}  // namespace swarmtrack
