#include "app/cli/reconstruction_args.h"

namespace swarmtrack::cli {

void ReconstructionArgs::Bind(ArgParser* args) {
  method = ReconstructionMethodName(run.method);
  kinetic = KineticModelName(run.joint.kinetic_model);
  sharing = BlobSharingName(run.joint.blob_sharing);
  no_smoothing = !run.joint.smooth_positions;
  args->AddChoice("--method", &method, {"joint", "rt", "tr", "trs"},
                  "joint (the paper's method) or a baseline: rt, tr, trs (metric rigs only; "
                  "they keep their own options, from the project with --project)");
  args->AddChoice("--kinetic", &kinetic, {"nn", "sm", "imnn", "imsm"},
                  "kinetic model: nn/sm in 3D, imnn/imsm on the image planes (F only)");
  args->Add("--epipolar-threshold", &run.joint.epipolar_threshold_px, "PX",
            "eps_e: pairing gate on (L1+L2)/2, also phi_e");
  args->Add("--kinetic-threshold", &run.joint.kinetic_threshold, "D",
            "eps_k: kinetic gate (world units or px); <= 0 = automatic");
  args->Add("--kinetic-threshold-ratio", &run.joint.kinetic_threshold_ratio, "R",
            "r_k: automatic eps_k = r_k * mean nearest-pairing distance");
  args->Add("--estimation-frames", &run.joint.estimation_frames, "N",
            "frames read ahead to estimate eps_k and N");
  args->Add("--switch-penalty-ratio", &run.joint.switch_penalty_ratio, "R",
            "eta / eps_k: visibility switching penalty");
  args->Add("--epipolar-weight", &run.joint.epipolar_weight, "W", "alpha~, weight of f_E");
  args->Add("--missing-match-weight", &run.joint.missing_match_weight, "W",
            "beta1~, weight of f_C1 (blobs without correspondence)");
  args->Add("--duplicate-match-weight", &run.joint.duplicate_match_weight, "W",
            "beta2~, weight of f_C2 (blobs with several correspondences)");
  args->Add("--kinetic-weight", &run.joint.kinetic_weight, "W", "gamma~, weight of f_K");
  args->Add("--match-normalizer", &run.joint.match_normalizer, "X", "phi_c, normalizer of f_C");
  args->Add("--slots", &run.joint.num_slots, "N", "configuration slots N; 0 = estimated");
  args->Add("--slot-margin-ratio", &run.joint.slot_margin_ratio, "R",
            "relative margin on the estimated N");
  args->Add("--slot-margin", &run.joint.slot_margin, "N", "absolute margin on the estimated N");
  args->Add("--assignments", &run.joint.num_assignments, "K",
            "K: assignments ranked per configuration");
  args->Add("--recompositions", &run.joint.num_recompositions, "K'",
            "K': recompositions of unmatched blobs per assignment");
  args->Add("--configurations", &run.joint.num_configurations, "K~",
            "K~: configurations kept per frame");
  args->Add("--initial-assignments", &run.joint.num_initial_assignments, "K", "K at the first frame");
  args->Add("--reverse-start", &run.joint.reverse_start_frames, "N",
            "the first frame's pairings come from solving the first N frames backwards; "
            "0 = the paper's start (best epipolar assignments)");
  args->Add("--commit-delay", &run.joint.commit_delay, "L",
            "L: frames after which a frame is committed at the latest");
  args->AddChoice("--blob-sharing", &sharing, {"any", "merged", "none"},
                  "blobs that may serve two objects: any (paper), merged (marked by the "
                  "detector), none");
  args->Add("--merged-epipolar-margin", &run.joint.merged_epipolar_margin_px, "PX",
            "a blob marked merged may lie this far from its objects: its pairings are "
            "scored with rho x eps_e / (eps_e + PX)");
  args->Add("--sharing-price", &run.joint.sharing_price, "X",
            "blob price of the proposals, relative to gamma eta; 0 = plain assignment");
  args->Add("--pricing-rounds", &run.joint.pricing_rounds, "N", "re-solves raising blob prices");
  args->Add("--refine-depth", &run.joint.refine_depth, "N",
            "frames revisited by the cost-lowering local moves per new frame; 0 = off");
  args->Add("--refine-hold", &run.joint.refine_hold, "N",
            "frames held after refinement so short ghost tracks can be removed whole");
  args->Add("--bridge-max-gap", &run.joint.bridge_max_gap, "G",
            "join trajectories interrupted for at most G frames, interpolating the gap; "
            "-1 = never");
  args->Add("--bridge-gate-ratio", &run.joint.bridge_gate_ratio, "R",
            "largest extrapolation error of a join per gap frame + 1, relative to eps_k");
  args->Add("--bridge-min-length", &run.joint.bridge_min_length, "N",
            "fewest points a trajectory needs to be continued by a join");
  args->AddFlag("--no-smoothing", &no_smoothing,
                "keep each point's own triangulation (no smoothing of 3D positions over frames)");
  args->Add("--threads", &run.joint.num_threads, "N", "worker threads, 0 = all cores");
}

std::vector<std::string> ReconstructionArgs::Resolve() {
  run.method = *ParseReconstructionMethod(method);
  run.joint.kinetic_model = *ParseKineticModel(kinetic);
  run.joint.blob_sharing = *ParseBlobSharing(sharing);
  run.joint.smooth_positions = !no_smoothing;
  return run.Validate();
}

}  // namespace swarmtrack::cli
