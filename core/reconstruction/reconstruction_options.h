#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

// The kinetic models of the paper (section "Kinetic coherency").
enum class KineticModel {
  kNearestNeighbor,       // NN: 3D, J = 1, prediction = last position
  kSmoothMotion,          // SM: 3D, J = 2, prediction = 2 s_{t-1} - s_{t-2}
  kImageNearestNeighbor,  // IMNN: both image planes, J = 1 (works with F only)
  kImageSmoothMotion,     // IMSM: both image planes, J = 2 (works with F only)
};

// "nn", "sm", "imnn", "imsm".
const char* KineticModelName(KineticModel model);
std::optional<KineticModel> ParseKineticModel(const std::string& name);
// True for the models that need 3D points (a metric rig).
bool IsMetricModel(KineticModel model);
// J: how many previous positions the model uses.
int KineticHistory(KineticModel model);

// Which blobs may serve more than one object in a configuration.
enum class BlobSharing {
  kAny,     // the paper: any blob, penalized by f_C2
  kMerged,  // only blobs the detector marked `merged`, by at most two objects
  kNone,    // strict one-to-one: no blob is shared
};

const char* BlobSharingName(BlobSharing sharing);  // "any", "merged", "none"
std::optional<BlobSharing> ParseBlobSharing(const std::string& name);

// Every parameter of the joint stereo-matching and tracking reconstruction.
// Symbols refer to the paper (sections "Method" and "Cost function").
struct ReconstructionOptions {
  // eps_e: pairing gate on rho(p) = (L1 + L2) / 2, in ideal pixels; also phi_e.
  double epipolar_threshold_px = 5.0;
  // Kinetic model used by f_K.
  KineticModel kinetic_model = KineticModel::kSmoothMotion;
  // eps_k: kinetic gate (world units for NN/SM, pixels for IMNN/IMSM); also
  // phi_k. <= 0 means automatic: r_k * mean nearest-pairing distance.
  double kinetic_threshold = 0.0;
  // r_k of the automatic eps_k (> 1 in the paper).
  double kinetic_threshold_ratio = 1.2;
  // Frames read ahead to estimate eps_k and the slot count N.
  int estimation_frames = 50;
  // eta / eps_k: the visibility switching penalty relative to the kinetic gate
  // (the paper wants eta > eps_k).
  double switch_penalty_ratio = 1.5;

  // Relative weights alpha~, beta1~, beta2~, gamma~ of f_E, f_C1, f_C2, f_K.
  double epipolar_weight = 0.4;
  double missing_match_weight = 1.7;
  double duplicate_match_weight = 1.0;
  double kinetic_weight = 1.0;
  // phi_c, the normalizer of f_C1 and f_C2 (beta = beta~ / phi_c).
  double match_normalizer = 1.0;

  // N: configuration slots. 0 = estimated: the most blobs seen in one view
  // over the estimation frames, times (1 + slot_margin_ratio), plus
  // slot_margin. The slot count grows when a frame needs more.
  int num_slots = 0;
  double slot_margin_ratio = 0.1;  // relative margin on the estimated N
  int slot_margin = 5;             // absolute margin on the estimated N

  // K: assignments of present objects to pairings ranked per configuration.
  int num_assignments = 6;
  // K': recompositions of unmatched blobs into free slots per assignment.
  int num_recompositions = 2;
  // K~: configurations kept per frame.
  int num_configurations = 15;
  // K at the initial frame (left-right assignments).
  int num_initial_assignments = 40;
  // The first frame's configuration is the one found by solving the first
  // this many frames backwards in time, where the first frame comes last,
  // with the objects' motion known (at most estimation_frames are used).
  // 0 or 1 = the paper's start: the K best assignments by epipolar cost.
  int reverse_start_frames = 20;
  // L: a frame is committed at the latest this many frames after it was
  // solved (N-scan pruning); earlier when all configurations agree on it.
  int commit_delay = 10;

  // Local refinement of the committed configurations (LocalRefiner): frames
  // revisited per new frame by cost-lowering moves; 0 = the paper's plain search.
  int refine_depth = 3;
  // Frames kept after their last revisit before they are emitted, so that a
  // short ghost track can still be removed whole (memory grows with it).
  int refine_hold = 8;

  // Trajectories interrupted for at most this many frames are joined when
  // both pieces' constant-velocity extrapolations over the gap agree; the
  // missing frames are interpolated (flag `interpolated`). -1 = never join
  // (default: joins raise CP and IDF1 but lower CT and PR on the protocol,
  // since a join with a piece holding a ghost frame makes both pieces wrong).
  int bridge_max_gap = -1;
  // Largest mean extrapolation error of a join per frame of the gap + 1,
  // relative to eps_k.
  double bridge_gate_ratio = 1.0;
  // Fewest points a trajectory must have to be continued by a join (short
  // pieces are mostly ghosts, and their velocity is unreliable).
  int bridge_min_length = 8;
  // Points a join may drop from each side (the last of the ended piece, the
  // first of the new one), where a ghost pairing sits when the object was
  // lost in one view; the dropped frames are filled like the gap.
  int bridge_max_trim = 1;
  // A join must beat the new piece's next candidate by this factor.
  double bridge_ambiguity_ratio = 1.5;
  // Smooth each emitted trajectory's 3D positions over neighbouring frames
  // with the weight its own noise calls for (SmoothTrackPositions: less
  // triangulation noise); image positions stay the blobs'.
  bool smooth_positions = true;

  // Which blobs may serve more than one object.
  BlobSharing blob_sharing = BlobSharing::kAny;
  // A blob marked merged lies up to this far (pixels) from the centres of the
  // objects it stands for: its pairings pass rho < eps_e + this and cost
  // rho eps_e / (eps_e + this). 0 = as any blob. Default: the mean offset
  // under the protocol's merge rule (centres < 5 px apart merge at their mean).
  double merged_epipolar_margin_px = 1.5;
  // Proposal step: price added per round to a blob that two objects share
  // (unless marked merged), relative to gamma eta; 0 = the paper's plain
  // assignment. Steers the K best proposals towards one object per blob.
  double sharing_price = 0.1;
  // Proposal step: re-solves that raise the prices of shared blobs.
  int pricing_rounds = 5;
  // Worker threads for the per-configuration expansion; 0 = all cores.
  // The result does not depend on it.
  int num_threads = 1;

  // Problems in words; empty when valid.
  std::vector<std::string> Validate() const;
};

}  // namespace swarmtrack
