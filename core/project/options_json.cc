#include "core/project/options_json.h"

namespace swarmtrack {

const OptionsTable<DetectionOptions>& DetectionOptionsTable() {
  using O = DetectionOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Choice("polarity", &O::polarity, {Polarity::kDarkOnBright, Polarity::kBrightOnDark},
                  &PolarityName)
          .Integer("background_frames", &O::background_frames)
          .Choice("threshold_mode", &O::threshold_mode,
                  {ThresholdMode::kAutomatic, ThresholdMode::kAbsolute}, &ThresholdModeName)
          .Number("threshold", &O::threshold)
          .Number("noise_factor", &O::noise_factor)
          .Integer("opening_radius", &O::opening_radius)
          .Integer("min_area", &O::min_area)
          .Integer("max_area", &O::max_area)
          .Boolean("mark_merged", &O::mark_merged)
          .Number("merged_area_factor", &O::merged_area_factor)
          .Number("typical_area", &O::typical_area)
          .Integer("first_frame", &O::first_frame)
          .Integer("last_frame", &O::last_frame)
          .Choice("bad_frames", &O::bad_frames, {BadFramePolicy::kFail, BadFramePolicy::kSkip},
                  &BadFramePolicyName);
  return table;
}

const OptionsTable<ReconstructionOptions>& ReconstructionOptionsTable() {
  using O = ReconstructionOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Number("epipolar_threshold_px", &O::epipolar_threshold_px)
          .Choice("kinetic_model", &O::kinetic_model,
                  {KineticModel::kNearestNeighbor, KineticModel::kSmoothMotion,
                   KineticModel::kImageNearestNeighbor, KineticModel::kImageSmoothMotion},
                  &KineticModelName)
          .Number("kinetic_threshold", &O::kinetic_threshold)
          .Number("kinetic_threshold_ratio", &O::kinetic_threshold_ratio)
          .Integer("estimation_frames", &O::estimation_frames)
          .Number("switch_penalty_ratio", &O::switch_penalty_ratio)
          .Number("epipolar_weight", &O::epipolar_weight)
          .Number("missing_match_weight", &O::missing_match_weight)
          .Number("duplicate_match_weight", &O::duplicate_match_weight)
          .Number("kinetic_weight", &O::kinetic_weight)
          .Number("match_normalizer", &O::match_normalizer)
          .Integer("num_slots", &O::num_slots)
          .Number("slot_margin_ratio", &O::slot_margin_ratio)
          .Integer("slot_margin", &O::slot_margin)
          .Integer("num_assignments", &O::num_assignments)
          .Integer("num_recompositions", &O::num_recompositions)
          .Integer("num_configurations", &O::num_configurations)
          .Integer("num_initial_assignments", &O::num_initial_assignments)
          .Integer("reverse_start_frames", &O::reverse_start_frames)
          .Integer("commit_delay", &O::commit_delay)
          .Integer("refine_depth", &O::refine_depth)
          .Integer("refine_hold", &O::refine_hold)
          .Integer("bridge_max_gap", &O::bridge_max_gap)
          .Number("bridge_gate_ratio", &O::bridge_gate_ratio)
          .Integer("bridge_min_length", &O::bridge_min_length)
          .Boolean("smooth_positions", &O::smooth_positions)
          .Choice("blob_sharing", &O::blob_sharing,
                  {BlobSharing::kAny, BlobSharing::kMerged, BlobSharing::kNone}, &BlobSharingName)
          .Number("merged_epipolar_margin_px", &O::merged_epipolar_margin_px)
          .Number("sharing_price", &O::sharing_price)
          .Integer("pricing_rounds", &O::pricing_rounds)
          .Integer("num_threads", &O::num_threads);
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

const OptionsTable<ReconstructionRunOptions>& ReconstructionRunOptionsTable() {
  using O = ReconstructionRunOptions;
  static const OptionsTable<O> table =
      OptionsTable<O>()
          .Choice("method", &O::method,
                  {ReconstructionMethod::kJoint, ReconstructionMethod::kRt,
                   ReconstructionMethod::kTr, ReconstructionMethod::kTrs},
                  &ReconstructionMethodName)
          .Nested("joint", &O::joint, ReconstructionOptionsTable())
          .Nested("rt", &O::rt, RtOptionsTable())
          .Nested("tr", &O::tr, TrOptionsTable())
          .Nested("trs", &O::trs, TrsOptionsTable());
  return table;
}

}  // namespace swarmtrack
