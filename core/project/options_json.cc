#include "core/project/options_json.h"

namespace swarmtrack {

const OptionsTable<DetectionOptions>& DetectionOptionsTable() {
  using O = DetectionOptions;
  // --threshold (one flag for threshold_mode and threshold) and the frame
  // sources' offsets and cache are bound by app/cli/detection_args.cc.
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Section(SWARMTRACK_TR("Options", "Objects"))
          .Choice(
              "polarity", &O::polarity, {Polarity::kDarkOnBright, Polarity::kBrightOnDark},
              &PolarityName,
              {"--polarity", "", "objects darker (dark) or brighter (bright) than the background",
               SWARMTRACK_TR("Options", "Objects are"),
               SWARMTRACK_TR("Options",
                             "Whether the animals look darker than the background (backlit "
                             "flies) or brighter (birds lit against a dark sky).")},
              {SWARMTRACK_TR("Options", "darker than the background"),
               SWARMTRACK_TR("Options", "brighter than the background")})
          .Integer("min_area", &O::min_area,
                   {"--min-area", "PX", "smallest blob kept, pixels",
                    SWARMTRACK_TR("Options", "Smallest blob (px)"),
                    SWARMTRACK_TR("Options", "Blobs with fewer pixels are dropped as noise.")})
          .Integer("max_area", &O::max_area,
                   {"--max-area", "PX", "largest blob kept, pixels",
                    SWARMTRACK_TR("Options", "Largest blob (px)"),
                    SWARMTRACK_TR("Options",
                                  "Blobs with more pixels are dropped (shadows, the "
                                  "edge of the tank).")})
          .Integer("opening_radius", &O::opening_radius,
                   {"--opening", "R", "morphological opening radius in pixels (0 = none)",
                    SWARMTRACK_TR("Options", "Opening radius (px)"),
                    SWARMTRACK_TR("Options",
                                  "Erodes then dilates the foreground by this radius to remove "
                                  "specks and thin bridges between animals; 0 = off.")})
          .Section(SWARMTRACK_TR("Options", "Background and threshold"))
          .Integer("background_frames", &O::background_frames,
                   {"--background-frames", "N",
                    "frames sampled over the sequence for the median background",
                    SWARMTRACK_TR("Options", "Background frames"),
                    SWARMTRACK_TR("Options",
                                  "How many frames, spread over the whole recording, make the "
                                  "median background image. More frames remove slow animals "
                                  "better but take longer.")})
          .Choice("threshold_mode", &O::threshold_mode,
                  {ThresholdMode::kAutomatic, ThresholdMode::kAbsolute}, &ThresholdModeName,
                  {nullptr, "", "", SWARMTRACK_TR("Options", "Threshold"),
                   SWARMTRACK_TR("Options",
                                 "Automatic: a multiple of the image noise, measured per camera. "
                                 "Absolute: a fixed difference from the background in grey "
                                 "levels.")},
                  {SWARMTRACK_TR("Options", "automatic, from the image noise"),
                   SWARMTRACK_TR("Options", "absolute, in grey levels")})
          .Number("noise_factor", &O::noise_factor,
                  {"--noise-factor", "K", "automatic threshold = K x robust noise sigma",
                   SWARMTRACK_TR("Options", "Noise factor"),
                   SWARMTRACK_TR("Options",
                                 "The automatic threshold is this many times the noise level. "
                                 "Raise it when noise is detected as animals, lower it when "
                                 "faint animals are missed.")})
          .Number("threshold", &O::threshold,
                  {nullptr, "", "", SWARMTRACK_TR("Options", "Absolute threshold (grey levels)"),
                   SWARMTRACK_TR("Options",
                                 "A pixel is foreground when it differs from the background by "
                                 "at least this much (0..255 for 8-bit images, 0..65535 for "
                                 "16-bit).")})
          .Section(SWARMTRACK_TR("Options", "Touching animals"))
          .Boolean("mark_merged", &O::mark_merged,
                   {"--no-merged", "", "do not mark merged blobs",
                    SWARMTRACK_TR("Options", "Mark merged blobs"),
                    SWARMTRACK_TR("Options",
                                  "Marks blobs much larger than usual as two or more animals "
                                  "seen as one, so the reconstruction may give them to several "
                                  "tracks.")})
          .Number(
              "merged_area_factor", &O::merged_area_factor,
              {"--merged-factor", "F", "blobs with area >= F x the typical area are marked merged",
               SWARMTRACK_TR("Options", "Merged when area is x typical"),
               SWARMTRACK_TR("Options",
                             "A blob is marked merged when its area is at least this many "
                             "times the typical blob area.")})
          .Number("typical_area", &O::typical_area,
                  {"--typical-area", "PX",
                   "typical blob area for the merged test (0 = median of all blobs)",
                   SWARMTRACK_TR("Options", "Typical blob area (px)"),
                   SWARMTRACK_TR("Options",
                                 "The area of one animal's blob; 0 = the median of "
                                 "all blobs of the camera.")})
          .Section(SWARMTRACK_TR("Options", "Frames"))
          .Integer(
              "first_frame", &O::first_frame,
              {"--first", "N", "first frame to process", SWARMTRACK_TR("Options", "First frame"),
               SWARMTRACK_TR("Options", "The first frame to detect in, counted from 0.")})
          .Integer("last_frame", &O::last_frame,
                   {"--last", "N", "last frame to process, inclusive (-1 = the end)",
                    SWARMTRACK_TR("Options", "Last frame"),
                    SWARMTRACK_TR("Options",
                                  "The last frame to detect in, included; -1 = the "
                                  "end of the recording.")})
          .Choice("bad_frames", &O::bad_frames, {BadFramePolicy::kFail, BadFramePolicy::kSkip},
                  &BadFramePolicyName,
                  {"--bad-frames", "",
                   "a frame that cannot be read (corrupt, video ends early): fail, or skip it "
                   "with a warning (no detections in that camera's frame)",
                   SWARMTRACK_TR("Options", "Unreadable frames"),
                   SWARMTRACK_TR("Options",
                                 "What a frame that cannot be read (a corrupt image, a video "
                                 "that ends early) does: stop the run with an error naming the "
                                 "file and the frame, or skip it (no detections in that "
                                 "camera's frame) and list it when the run ends.")},
                  {SWARMTRACK_TR("Options", "stop with an error"),
                   SWARMTRACK_TR("Options", "skip with a warning")});
  return table;
}

const OptionsTable<ReconstructionOptions>& ReconstructionOptionsTable() {
  using O = ReconstructionOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Section(SWARMTRACK_TR("Options", "Method"))
          .Choice("kinetic_model", &O::kinetic_model,
                  {KineticModel::kSmoothMotion, KineticModel::kNearestNeighbor,
                   KineticModel::kImageSmoothMotion, KineticModel::kImageNearestNeighbor},
                  &KineticModelName,
                  {"--kinetic", "",
                   "kinetic model: nn/sm in 3D, imnn/imsm on the image planes (F only)",
                   SWARMTRACK_TR("Options", "Motion model"),
                   SWARMTRACK_TR(
                       "Options",
                       "How an animal's next position is predicted. Smooth motion suits flying "
                       "animals that keep their speed; nearest neighbour suits erratic motion. The "
                       "image-plane models work when the calibration holds only the fundamental "
                       "matrix.")},
                  {SWARMTRACK_TR("Options", "smooth motion, 3D (SM)"),
                   SWARMTRACK_TR("Options", "nearest neighbour, 3D (NN)"),
                   SWARMTRACK_TR("Options", "smooth motion, image planes (IMSM)"),
                   SWARMTRACK_TR("Options", "nearest neighbour, image planes (IMNN)")})
          .Section(SWARMTRACK_TR("Options", "Gates"))
          .Number("epipolar_threshold_px", &O::epipolar_threshold_px,
                  {"--epipolar-threshold", "PX", "eps_e: pairing gate on (L1+L2)/2, also phi_e",
                   SWARMTRACK_TR("Options", "Epipolar gate (px)"),
                   SWARMTRACK_TR(
                       "Options",
                       "How far (in pixels) a blob may lie from the epipolar line of a blob in the "
                       "other camera and still be paired with it (eps_e). Raise it for a less "
                       "accurate calibration.")})
          .Number("kinetic_threshold", &O::kinetic_threshold,
                  {"--kinetic-threshold", "D",
                   "eps_k: kinetic gate (world units or px); <= 0 = automatic",
                   SWARMTRACK_TR("Options", "Motion gate"),
                   SWARMTRACK_TR(
                       "Options",
                       "How far an animal may move from its predicted position between two frames "
                       "(eps_k), in world units (3D models) or pixels (image models). 0 = "
                       "automatic, from the typical distance between blobs of consecutive "
                       "frames.")})
          .Number("kinetic_threshold_ratio", &O::kinetic_threshold_ratio,
                  {"--kinetic-threshold-ratio", "R",
                   "r_k: automatic eps_k = r_k * mean nearest-pairing distance",
                   SWARMTRACK_TR("Options", "Automatic motion gate ratio"),
                   SWARMTRACK_TR(
                       "Options",
                       "The automatic motion gate is this many times the typical frame-to-frame "
                       "distance (r_k, above 1).")})
          .Integer("estimation_frames", &O::estimation_frames,
                   {"--estimation-frames", "N", "frames read ahead to estimate eps_k and N",
                    SWARMTRACK_TR("Options", "Estimation frames"),
                    SWARMTRACK_TR("Options",
                                  "Frames read ahead to estimate the motion gate and the number of "
                                  "animals.")})
          .Number("switch_penalty_ratio", &O::switch_penalty_ratio,
                  {"--switch-penalty-ratio", "R", "eta / eps_k: visibility switching penalty",
                   SWARMTRACK_TR("Options", "Appear/disappear penalty"),
                   SWARMTRACK_TR(
                       "Options",
                       "The cost of an animal appearing or vanishing, relative to the motion gate "
                       "(eta / eps_k). Higher values keep tracks alive through short "
                       "occlusions.")})
          .Section(SWARMTRACK_TR("Options", "Cost weights"))
          .Number("epipolar_weight", &O::epipolar_weight,
                  {"--epipolar-weight", "W", "alpha~, weight of f_E",
                   SWARMTRACK_TR("Options", "Epipolar weight"),
                   SWARMTRACK_TR("Options",
                                 "Weight of the stereo-matching error in the cost (alpha~).")})
          .Number("missing_match_weight", &O::missing_match_weight,
                  {"--missing-match-weight", "W",
                   "beta1~, weight of f_C1 (blobs without correspondence)",
                   SWARMTRACK_TR("Options", "Unmatched blob weight"),
                   SWARMTRACK_TR("Options",
                                 "Penalty for a blob left without a partner in the other camera "
                                 "(beta1~).")})
          .Number("duplicate_match_weight", &O::duplicate_match_weight,
                  {"--duplicate-match-weight", "W",
                   "beta2~, weight of f_C2 (blobs with several correspondences)",
                   SWARMTRACK_TR("Options", "Shared blob weight"),
                   SWARMTRACK_TR("Options",
                                 "Penalty for a blob used by more than one animal (beta2~).")})
          .Number("kinetic_weight", &O::kinetic_weight,
                  {"--kinetic-weight", "W", "gamma~, weight of f_K",
                   SWARMTRACK_TR("Options", "Motion weight"),
                   SWARMTRACK_TR("Options",
                                 "Weight of the motion prediction error in the cost (gamma~).")})
          .Number("match_normalizer", &O::match_normalizer,
                  {"--match-normalizer", "X", "phi_c, normalizer of f_C",
                   SWARMTRACK_TR("Options", "Match cost scale"),
                   SWARMTRACK_TR("Options",
                                 "Scale of the unmatched and shared blob penalties (phi_c).")})
          .Section(SWARMTRACK_TR("Options", "Search"))
          .Integer("num_slots", &O::num_slots,
                   {"--slots", "N", "configuration slots N; 0 = estimated",
                    SWARMTRACK_TR("Options", "Animals (slots)"),
                    SWARMTRACK_TR(
                        "Options",
                        "How many animals the search follows at most (N). 0 = estimated from the "
                        "largest number of blobs seen in one image; it grows when needed.")})
          .Number("slot_margin_ratio", &O::slot_margin_ratio,
                  {"--slot-margin-ratio", "R", "relative margin on the estimated N",
                   SWARMTRACK_TR("Options", "Slot margin (relative)"),
                   SWARMTRACK_TR("Options",
                                 "Extra slots on top of the estimate, as a fraction of it.")})
          .Integer("slot_margin", &O::slot_margin,
                   {"--slot-margin", "N", "absolute margin on the estimated N",
                    SWARMTRACK_TR("Options", "Slot margin"),
                    SWARMTRACK_TR("Options", "Extra slots on top of the estimate.")})
          .Integer(
              "num_assignments", &O::num_assignments,
              {"--assignments", "K", "K: assignments ranked per configuration",
               SWARMTRACK_TR("Options", "Assignments per hypothesis"),
               SWARMTRACK_TR("Options",
                             "How many ways of continuing each hypothesis are tried per frame (K). "
                             "More is slower and more thorough.")})
          .Integer(
              "num_recompositions", &O::num_recompositions,
              {"--recompositions", "K'", "K': recompositions of unmatched blobs per assignment",
               SWARMTRACK_TR("Options", "Recompositions"),
               SWARMTRACK_TR(
                   "Options",
                   "How many ways of starting new tracks from unmatched blobs are tried per "
                   "assignment (K').")})
          .Integer("num_configurations", &O::num_configurations,
                   {"--configurations", "K~", "K~: configurations kept per frame",
                    SWARMTRACK_TR("Options", "Hypotheses kept"),
                    SWARMTRACK_TR(
                        "Options",
                        "How many competing hypotheses are kept per frame (K~). More is slower "
                        "and recovers better from mistakes.")})
          .Integer("num_initial_assignments", &O::num_initial_assignments,
                   {"--initial-assignments", "K", "K at the first frame",
                    SWARMTRACK_TR("Options", "Hypotheses at the first frame"),
                    SWARMTRACK_TR("Options",
                                  "How many left-right pairings are tried at the first frame.")})
          .Integer("reverse_start_frames", &O::reverse_start_frames,
                   {"--reverse-start", "N",
                    "the first frame's pairings come from solving the first N frames backwards; "
                    "0 = the paper's start (best epipolar assignments)",
                    SWARMTRACK_TR("Options", "Backward start (frames)"),
                    SWARMTRACK_TR(
                        "Options",
                        "The first frame's left-right matches are chosen by solving this many "
                        "frames backwards in time, so that the objects' motion decides them and "
                        "not only the epipolar lines. 0 = the paper's start (the best epipolar "
                        "matches).")})
          .Integer(
              "commit_delay", &O::commit_delay,
              {"--commit-delay", "L", "L: frames after which a frame is committed at the latest",
               SWARMTRACK_TR("Options", "Decision delay (frames)"),
               SWARMTRACK_TR(
                   "Options",
                   "A frame is decided at the latest this many frames later (L); earlier "
                   "when all hypotheses agree. Longer delays fix more mistakes and use more "
                   "memory.")})
          .Integer(
              "refine_depth", &O::refine_depth,
              {"--refine-depth", "N",
               "frames revisited by the cost-lowering local moves per new frame; 0 = off",
               SWARMTRACK_TR("Options", "Refinement depth (frames)"),
               SWARMTRACK_TR("Options",
                             "Decided frames revisited for each new frame, to undo local mistakes "
                             "(swapped blobs, switched identities, ghost tracks). 0 = the paper's "
                             "plain search.")})
          .Integer("refine_hold", &O::refine_hold,
                   {"--refine-hold", "N",
                    "frames held after refinement so short ghost tracks can be removed whole",
                    SWARMTRACK_TR("Options", "Refinement hold (frames)"),
                    SWARMTRACK_TR(
                        "Options",
                        "Frames kept after their last revisit before they are written, so that a "
                        "short ghost track can still be removed whole. Longer uses more "
                        "memory.")})
          .Section(SWARMTRACK_TR("Options", "Tracks out"))
          .Boolean("smooth_positions", &O::smooth_positions,
                   {"--no-smoothing", "",
                    "keep each point's own triangulation (no smoothing of 3D positions over "
                    "frames)",
                    SWARMTRACK_TR("Options", "Smooth 3D positions"),
                    SWARMTRACK_TR(
                        "Options",
                        "Reduces triangulation noise by smoothing each track's 3D positions as "
                        "much as its own noise calls for (accurate tracks are left as they are). "
                        "Image positions stay the blobs'.")})
          .Integer("bridge_max_gap", &O::bridge_max_gap,
                   {"--bridge-max-gap", "G",
                    "join trajectories interrupted for at most G frames, interpolating the gap; "
                    "-1 = never",
                    SWARMTRACK_TR("Options", "Join gaps up to (frames)"),
                    SWARMTRACK_TR(
                        "Options",
                        "Joins a track that ends with one that starts at most this many frames "
                        "later when both continue each other's motion; the missing frames are "
                        "interpolated and flagged. -1 = never join (joins give more complete "
                        "tracks, and a wrong join makes both pieces wrong).")})
          .Number("bridge_gate_ratio", &O::bridge_gate_ratio,
                  {"--bridge-gate-ratio", "R",
                   "largest extrapolation error of a join per gap frame + 1, relative to eps_k",
                   SWARMTRACK_TR("Options", "Join tolerance"),
                   SWARMTRACK_TR(
                       "Options",
                       "How far the two pieces' extrapolations may disagree per frame of the gap, "
                       "relative to the motion threshold.")})
          .Integer(
              "bridge_min_length", &O::bridge_min_length,
              {"--bridge-min-length", "N",
               "fewest points a trajectory needs to be continued by a join",
               SWARMTRACK_TR("Options", "Join only tracks of at least (points)"),
               SWARMTRACK_TR("Options",
                             "Short pieces are mostly ghosts and their velocity is unreliable.")})
          .Integer(
              "bridge_max_trim", &O::bridge_max_trim,
              {"--bridge-max-trim", "N",
               "points a join may drop from each piece's end, where a ghost pairing sits "
               "when the object was lost in one view; the dropped frames are filled",
               SWARMTRACK_TR("Options", "Join may drop end points"),
               SWARMTRACK_TR("Options",
                             "When an animal is lost in one camera, its last point before the gap "
                             "is often a wrong pairing. A join may drop this many points at each "
                             "end and fill them like the gap.")})
          .Number("bridge_ambiguity_ratio", &O::bridge_ambiguity_ratio,
                  {"--bridge-ambiguity-ratio", "R",
                   "a join must fit R times better than the next candidate, or it is not made",
                   SWARMTRACK_TR("Options", "Join only when unambiguous (ratio)"),
                   SWARMTRACK_TR("Options",
                                 "A join is made only when it fits this many times better than "
                                 "any other track that could continue there.")})
          .Section(SWARMTRACK_TR("Options", "Shared blobs"))
          .Choice("blob_sharing", &O::blob_sharing,
                  {BlobSharing::kAny, BlobSharing::kMerged, BlobSharing::kNone}, &BlobSharingName,
                  {"--blob-sharing", "",
                   "blobs that may serve two objects: any (paper), merged (marked by the "
                   "detector), none",
                   SWARMTRACK_TR("Options", "Blobs shared by animals"),
                   SWARMTRACK_TR("Options",
                                 "Which blobs may stand for two animals at once: any (the paper; "
                                 "penalized), only those the detector marked merged, or none.")},
                  {SWARMTRACK_TR("Options", "any blob, penalized"),
                   SWARMTRACK_TR("Options", "only merged blobs"), SWARMTRACK_TR("Options", "none")})
          .Number("merged_epipolar_margin_px", &O::merged_epipolar_margin_px,
                  {"--merged-epipolar-margin", "PX",
                   "a blob marked merged may lie this far from its objects: its pairings are "
                   "scored with rho x eps_e / (eps_e + PX)",
                   SWARMTRACK_TR("Options", "Merged blob margin (px)"),
                   SWARMTRACK_TR(
                       "Options",
                       "A blob the detector marked merged lies up to this far from the animals it "
                       "stands for: its pairings get this much more room on the epipolar line. "
                       "0 = as any blob.")})
          .Number("sharing_price", &O::sharing_price,
                  {"--sharing-price", "X",
                   "blob price of the proposals, relative to gamma eta; 0 = plain assignment",
                   SWARMTRACK_TR("Options", "Sharing price"),
                   SWARMTRACK_TR(
                       "Options",
                       "Steers the proposals towards one animal per blob; 0 = the paper's plain "
                       "assignment.")})
          .Integer(
              "pricing_rounds", &O::pricing_rounds,
              {"--pricing-rounds", "N", "re-solves raising blob prices",
               SWARMTRACK_TR("Options", "Pricing rounds"),
               SWARMTRACK_TR("Options",
                             "How often the proposals are re-solved with raised prices for shared "
                             "blobs.")})
          .Section(SWARMTRACK_TR("Options", "Performance"))
          .Integer("num_threads", &O::num_threads,
                   {"--threads", "N", "worker threads, 0 = all cores",
                    SWARMTRACK_TR("Options", "Threads"),
                    SWARMTRACK_TR("Options",
                                  "Worker threads; 0 = all cores. The result is the same for any "
                                  "number.")});
  return table;
}

const OptionsTable<GoaOptions>& GoaOptionsTable() {
  using O = GoaOptions;
  static const OptionsTable<O> table = OptionsTable<O>()
                                           .Number("max_displacement", &O::max_displacement)
                                           .Number("max_cost", &O::max_cost)
                                           .Number("direction_weight", &O::direction_weight)
                                           .Integer("max_missed_frames", &O::max_missed_frames)
                                           .Integer("min_observed", &O::min_observed);
  return table;
}

const OptionsTable<RtOptions>& RtOptionsTable() {
  using O = RtOptions;
  static const OptionsTable<O> table = OptionsTable<O>()
                                           .Number("epipolar_gate_px", &O::epipolar_gate_px)
                                           .Nested("tracker", &O::tracker, GoaOptionsTable())
                                           .Number("max_reprojection_px", &O::max_reprojection_px);
  return table;
}

const OptionsTable<TrOptions>& TrOptionsTable() {
  using O = TrOptions;
  static const OptionsTable<O> table = OptionsTable<O>()
                                           .Nested("tracker", &O::tracker, GoaOptionsTable())
                                           .Number("track_gate_px", &O::track_gate_px)
                                           .Integer("min_overlap", &O::min_overlap);
  return table;
}

const OptionsTable<TrsOptions>& TrsOptionsTable() {
  using O = TrsOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Number("search_radius_px", &O::search_radius_px)
          .Number("ambiguity_radius_px", &O::ambiguity_radius_px)
          .Integer("min_segment_length", &O::min_segment_length)
          .Number("segment_gate_px", &O::segment_gate_px)
          .Integer("matching_rounds", &O::matching_rounds)
          .Integer("max_gap", &O::max_gap)
          .Number("stitch_gate", &O::stitch_gate)
          .Number("stitch_gate_per_frame", &O::stitch_gate_per_frame);
  return table;
}

const OptionsTable<RunCheckOptions>& RunCheckOptionsTable() {
  using O = RunCheckOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Section(SWARMTRACK_TR("Options", "Checks after the run"))
          .Integer("expected_objects", &O::expected_objects,
                   {"--expected-objects", "N",
                    "objects you expect in view, for the checks after the run; 0 = unknown (the "
                    "tracks stand in)",
                    SWARMTRACK_TR("Options", "Objects expected in view"),
                    SWARMTRACK_TR("Options",
                                  "How many animals you expect in view at once, so that too "
                                  "many or too few blobs are noticed; 0 = unknown (the "
                                  "reconstructed tracks stand in).")})
          .Number("blob_excess_ratio", &O::blob_excess_ratio,
                  {"--check-blob-excess", "R",
                   "warn when a camera's blobs per frame are R times the objects (or 1/R)",
                   SWARMTRACK_TR("Options", "Blob count warning (x objects)"),
                   SWARMTRACK_TR("Options",
                                 "Warn when a camera sees this many times more blobs per frame "
                                 "than the animals expected or followed (or this many times "
                                 "fewer).")})
          .Number("faint_contrast_fraction", &O::faint_contrast_fraction,
                  {"--check-faint-contrast", "F",
                   "a blob is faint below this fraction of the camera's typical bright contrast",
                   SWARMTRACK_TR("Options", "Faint blob contrast (fraction)"),
                   SWARMTRACK_TR("Options",
                                 "A blob is faint when its contrast is below this fraction of "
                                 "the camera's bright blobs; many faint blobs point to noise or "
                                 "compression artefacts.")})
          .Number("count_jump_fraction", &O::count_jump_fraction,
                  {"--check-count-jump", "F",
                   "a frame's blob count jumps when it differs by more than F from the median "
                   "of the 11 frames around it",
                   SWARMTRACK_TR("Options", "Blob count jump (fraction)"),
                   SWARMTRACK_TR("Options",
                                 "A frame's blob count jumps when it differs by more than this "
                                 "fraction from the frames around it (flicker, dropped "
                                 "frames).")})
          .Number("jumping_frames_fraction", &O::jumping_frames_fraction,
                  {"--check-jumping-frames", "F",
                   "warn when more than this fraction of a camera's frames jump",
                   SWARMTRACK_TR("Options", "Jumping frames warning (fraction)"),
                   SWARMTRACK_TR("Options",
                                 "Warn when more than this fraction of a camera's frames have a "
                                 "jumping blob count.")})
          .Integer("short_track_points", &O::short_track_points,
                   {"--check-short-track", "N", "tracks with fewer points than N are short",
                    SWARMTRACK_TR("Options", "Short track (points)"),
                    SWARMTRACK_TR("Options", "Tracks with fewer points than this are short.")})
          .Number("short_tracks_fraction", &O::short_tracks_fraction,
                  {"--check-short-tracks", "F",
                   "warn when more than this fraction of the tracks are short",
                   SWARMTRACK_TR("Options", "Short tracks warning (fraction)"),
                   SWARMTRACK_TR("Options",
                                 "Warn when more than this fraction of the tracks are short: "
                                 "the motion gate may be too tight, or the frame rate too "
                                 "low.")})
          .Number("candidates_per_blob", &O::candidates_per_blob,
                  {"--check-candidates", "N",
                   "warn when a left blob has more than N right blobs within the epipolar gate, "
                   "on average",
                   SWARMTRACK_TR("Options", "Epipolar candidates warning"),
                   SWARMTRACK_TR("Options",
                                 "Warn when a blob has more than this many candidates in the "
                                 "other camera within the epipolar gate, on average: the gate "
                                 "may be too wide for the density.")})
          .Number("unpaired_blobs_fraction", &O::unpaired_blobs_fraction,
                  {"--check-unpaired", "F",
                   "warn when more than this fraction of left blobs have no right blob within "
                   "the epipolar gate",
                   SWARMTRACK_TR("Options", "Unpaired blobs warning (fraction)"),
                   SWARMTRACK_TR("Options",
                                 "Warn when more than this fraction of the blobs have no "
                                 "partner within the epipolar gate: the calibration may not fit "
                                 "the images, or the gate is too tight.")})
          .Integer("sample_frames", &O::sample_frames,
                   {"--check-sample-frames", "N", "frames the epipolar checks look at",
                    SWARMTRACK_TR("Options", "Frames checked"),
                    SWARMTRACK_TR("Options",
                                  "How many frames the epipolar checks look at, spread over "
                                  "the recording.")});
  return table;
}

const OptionsTable<ReconstructionRunOptions>& ReconstructionRunOptionsTable() {
  using O = ReconstructionRunOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Section(SWARMTRACK_TR("Options", "Method"))
          .Choice("method", &O::method,
                  {ReconstructionMethod::kJoint, ReconstructionMethod::kRt,
                   ReconstructionMethod::kTr, ReconstructionMethod::kTrs},
                  &ReconstructionMethodName,
                  {"--method", "",
                   "joint (the paper's method) or a baseline: rt, tr, trs (metric rigs only; "
                   "they keep their own options, from the project with --project)",
                   SWARMTRACK_TR("Options", "Method"),
                   SWARMTRACK_TR("Options",
                                 "Joint: the paper's method, which matches the two cameras and "
                                 "tracks in one step. The others are the baselines it is "
                                 "compared with, with their default settings: RT matches then "
                                 "tracks in 3D, TR tracks in each image then matches the tracks, "
                                 "TRS also cuts ambiguous 2D tracks and stitches the 3D "
                                 "pieces.")},
                  {SWARMTRACK_TR("Options", "joint matching and tracking"),
                   SWARMTRACK_TR("Options", "RT: reconstruct, then track"),
                   SWARMTRACK_TR("Options", "TR: track, then reconstruct"),
                   SWARMTRACK_TR("Options", "TRS: track, reconstruct, stitch")})
          .Nested("joint", &O::joint, ReconstructionOptionsTable())
          .Nested("rt", &O::rt, RtOptionsTable())
          .Nested("tr", &O::tr, TrOptionsTable())
          .Nested("trs", &O::trs, TrsOptionsTable())
          .Nested("checks", &O::checks, RunCheckOptionsTable());
  return table;
}

nlohmann::json RunParametersJson(const DetectionOptions& detection,
                                 const ReconstructionRunOptions& reconstruction) {
  return {{"detection", nlohmann::json::parse(DetectionOptionsTable().ToJson(detection).dump())},
          {"reconstruction",
           nlohmann::json::parse(ReconstructionRunOptionsTable().ToJson(reconstruction).dump())}};
}

}  // namespace swarmtrack
