#pragma once

#include "core/reconstruction/frame_pairings.h"
#include "core/reconstruction/reconstruction_options.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace swarmtrack {

// Slot contents: a pairing index into its frame's pairings, or kDummy (the
// paper's dummy pairing O, "absent"). Slots past the end of a vector are O.
constexpr int32_t kDummy = -1;
using SlotPairings = std::vector<int32_t>;

// (Not named `slots`: Qt defines that word away, and this header reaches Qt code.)
inline int32_t SlotAt(const SlotPairings& configuration, size_t slot) {
  return slot < configuration.size() ? configuration[slot] : kDummy;
}

// The absolute weights and thresholds of the cost function, after the
// paper's normalization: alpha = alpha~ / phi_e with phi_e = eps_e,
// beta_i = beta_i~ / phi_c, gamma = gamma~ / phi_k with phi_k = eps_k.
struct CostParameters {
  KineticModel model = KineticModel::kSmoothMotion;  // f_k
  double epipolar_threshold = 5.0;                   // eps_e (pixels)
  double kinetic_threshold = 1.0;                    // eps_k (world units or pixels)
  double switch_penalty = 1.2;                       // eta, in the units of f_k
  double alpha = 0.2;                                // weight of f_E
  double beta1 = 1.0;                                // weight of f_C1
  double beta2 = 1.0;                                // weight of f_C2
  double gamma = 1.0;                                // weight of f_K

  static CostParameters FromOptions(const ReconstructionOptions& options, double kinetic_threshold);
};

// The position a kinetic model works on: the 3D point (x, y, z, 0) for NN and
// SM; (left x, left y, right x, right y) in ideal pixels for IMNN and IMSM.
using KineticPosition = Eigen::Vector4d;

KineticPosition KineticPositionOf(KineticModel model, const FramePairings& frame, int pairing);
// The model's distance between two positions: |d| in 3D, or the sum of the
// two image-plane distances.
double KineticDistance(KineticModel model, const KineticPosition& a, const KineticPosition& b);

// f_k^<j>(p) with j = min(J, history): the deviation of `current` from the
// model's prediction. history counts the object's previous positions that
// exist (0 at its first frame: f_k^<0> = 0; 1: nearest neighbour; 2 with
// J = 2: smooth motion). previous / before_previous are s_{t-1} / s_{t-2}.
double KineticDeviation(KineticModel model, int history, const KineticPosition& current,
                        const KineticPosition& previous, const KineticPosition& before_previous);

// The four terms of the incremental cost of one configuration X_t.
struct FrameCost {
  double epipolar = 0;   // f_E: mean rho over present objects (0 when none)
  double missing = 0;    // f_C1: blobs without correspondence / |M_t|
  double duplicate = 0;  // f_C2: sum over blobs of (NOC - 1) for NOC > 1, / |M_t|
  double kinetic = 0;    // f_K: (sum_{U_t} f_k + eta |V_t|) / |N*_{t-1} u N*_t|
  bool feasible = true;  // false when a gate (eps_e or eps_k) is exceeded
  double total = 0;      // alpha f_E + beta1 f_C1 + beta2 f_C2 + gamma f_K (inf if infeasible)
};

// f_E of a configuration.
double EpipolarTerm(const FramePairings& frame, const SlotPairings& slots);
// f_C1 and f_C2. NOC(i) counts the distinct blobs of the other view that
// blob i is paired with by some object.
void OneToOneTerms(const FramePairings& frame, const SlotPairings& slots, double* missing,
                   double* duplicate);

// The previous frames of a configuration, as far as they exist.
struct ConfigurationHistory {
  const FramePairings* previous_frame = nullptr;         // frame t-1, or null at the first frame
  const SlotPairings* previous_slots = nullptr;          // X_{t-1}
  const FramePairings* before_previous_frame = nullptr;  // frame t-2, or null
  const SlotPairings* before_previous_slots = nullptr;   // X_{t-2}
};

// f_K of X_t given its history; sets *feasible = false when an object of U_t
// deviates more than eps_k. 0 at the first frame.
double KineticTerm(const CostParameters& parameters, const FramePairings& frame,
                   const SlotPairings& slots, const ConfigurationHistory& history, bool* feasible);

// Delta E(X_t): every term, gates applied. At the first frame (no history)
// there is no kinetic term, as in the paper's total cost.
FrameCost EvaluateFrameCost(const CostParameters& parameters, const FramePairings& frame,
                            const SlotPairings& slots, const ConfigurationHistory& history);

// Whether the blob-sharing rule allows this configuration.
bool SharingAllowed(BlobSharing sharing, const FramePairings& frame, const SlotPairings& slots);

}  // namespace swarmtrack
