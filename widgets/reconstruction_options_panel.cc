#include "widgets/reconstruction_options_panel.h"

#include "widgets/document.h"

namespace swarmtrack {

void ReconstructionOptionsPanel::setRunOptions(const ReconstructionRunOptions& options) {
  run_ = options;
  form()->reload();
}

ReconstructionOptionsPanel::ReconstructionOptionsPanel(Document* document, QWidget* parent)
    : OptionsPanel(parent), document_(document) {
  setObjectName("ReconstructionOptionsPanel");
  ReconstructionOptions& o = run_.joint;
  OptionsForm* f = form();

  f->addSection(tr("Method"));
  f->addChoice<ReconstructionMethod>(
      "method", tr("Method"),
      tr("Joint: the paper's method, which matches the two cameras and tracks in one step. "
         "The others are the baselines it is compared with, with their default settings: "
         "RT matches then tracks in 3D, TR tracks in each image then matches the tracks, "
         "TRS also cuts ambiguous 2D tracks and stitches the 3D pieces."),
      &run_.method,
      {{tr("joint matching and tracking"), ReconstructionMethod::kJoint},
       {tr("RT: reconstruct, then track"), ReconstructionMethod::kRt},
       {tr("TR: track, then reconstruct"), ReconstructionMethod::kTr},
       {tr("TRS: track, reconstruct, stitch"), ReconstructionMethod::kTrs}});
  f->addChoice<KineticModel>(
      "kinetic_model", tr("Motion model"),
      tr("How an animal's next position is predicted. Smooth motion suits flying animals that "
         "keep their speed; nearest neighbour suits erratic motion. The image-plane models "
         "work when the calibration holds only the fundamental matrix."),
      &o.kinetic_model,
      {{tr("smooth motion, 3D (SM)"), KineticModel::kSmoothMotion},
       {tr("nearest neighbour, 3D (NN)"), KineticModel::kNearestNeighbor},
       {tr("smooth motion, image planes (IMSM)"), KineticModel::kImageSmoothMotion},
       {tr("nearest neighbour, image planes (IMNN)"), KineticModel::kImageNearestNeighbor}});

  f->addSection(tr("Frames"));
  f->addChoice<Frames>("frames", tr("Run on"),
                       tr("All frames, or a range: then only the tracks' points inside the range "
                          "are replaced. Verified tracks are never changed, and the blobs they "
                          "use are left out of the run."),
                       &frames_,
                       {{tr("all frames"), Frames::kAll}, {tr("a frame range"), Frames::kRange}});
  f->addInt("range_first", tr("First frame"), tr("First frame of the range, counted from 0."),
            &range_.first);
  f->addInt("range_last", tr("Last frame"),
            tr("Last frame of the range, included; -1 = the end of the recording."), &range_.last);
  f->addBool("detect_first", tr("Detect blobs first"),
             tr("Detect the blobs in the images again (with the options of Tools > Detect) "
                "before reconstructing; the new detections replace the loaded ones."),
             &detect_first_);

  f->addSection(tr("Gates"));
  f->addDouble("epipolar_threshold_px", tr("Epipolar gate (px)"),
               tr("How far (in pixels) a blob may lie from the epipolar line of a blob in the "
                  "other camera and still be paired with it (eps_e). Raise it for a less "
                  "accurate calibration."),
               &o.epipolar_threshold_px);
  f->addDouble("kinetic_threshold", tr("Motion gate"),
               tr("How far an animal may move from its predicted position between two frames "
                  "(eps_k), in world units (3D models) or pixels (image models). 0 = automatic, "
                  "from the typical distance between blobs of consecutive frames."),
               &o.kinetic_threshold);
  f->addDouble("kinetic_threshold_ratio", tr("Automatic motion gate ratio"),
               tr("The automatic motion gate is this many times the typical frame-to-frame "
                  "distance (r_k, above 1)."),
               &o.kinetic_threshold_ratio);
  f->addInt("estimation_frames", tr("Estimation frames"),
            tr("Frames read ahead to estimate the motion gate and the number of animals."),
            &o.estimation_frames);
  f->addDouble("switch_penalty_ratio", tr("Appear/disappear penalty"),
               tr("The cost of an animal appearing or vanishing, relative to the motion gate "
                  "(eta / eps_k). Higher values keep tracks alive through short occlusions."),
               &o.switch_penalty_ratio);

  f->addSection(tr("Cost weights"));
  f->addDouble("epipolar_weight", tr("Epipolar weight"),
               tr("Weight of the stereo-matching error in the cost (alpha~)."), &o.epipolar_weight);
  f->addDouble("missing_match_weight", tr("Unmatched blob weight"),
               tr("Penalty for a blob left without a partner in the other camera (beta1~)."),
               &o.missing_match_weight);
  f->addDouble("duplicate_match_weight", tr("Shared blob weight"),
               tr("Penalty for a blob used by more than one animal (beta2~)."),
               &o.duplicate_match_weight);
  f->addDouble("kinetic_weight", tr("Motion weight"),
               tr("Weight of the motion prediction error in the cost (gamma~)."),
               &o.kinetic_weight);
  f->addDouble("match_normalizer", tr("Match cost scale"),
               tr("Scale of the unmatched and shared blob penalties (phi_c)."),
               &o.match_normalizer);

  f->addSection(tr("Search"));
  f->addInt("num_slots", tr("Animals (slots)"),
            tr("How many animals the search follows at most (N). 0 = estimated from the "
               "largest number of blobs seen in one image; it grows when needed."),
            &o.num_slots);
  f->addDouble("slot_margin_ratio", tr("Slot margin (relative)"),
               tr("Extra slots on top of the estimate, as a fraction of it."),
               &o.slot_margin_ratio);
  f->addInt("slot_margin", tr("Slot margin"), tr("Extra slots on top of the estimate."),
            &o.slot_margin);
  f->addInt("num_assignments", tr("Assignments per hypothesis"),
            tr("How many ways of continuing each hypothesis are tried per frame (K). More is "
               "slower and more thorough."),
            &o.num_assignments);
  f->addInt("num_recompositions", tr("Recompositions"),
            tr("How many ways of starting new tracks from unmatched blobs are tried per "
               "assignment (K')."),
            &o.num_recompositions);
  f->addInt("num_configurations", tr("Hypotheses kept"),
            tr("How many competing hypotheses are kept per frame (K~). More is slower and "
               "recovers better from mistakes."),
            &o.num_configurations);
  f->addInt("num_initial_assignments", tr("Hypotheses at the first frame"),
            tr("How many left-right pairings are tried at the first frame."),
            &o.num_initial_assignments);
  f->addInt("reverse_start_frames", tr("Backward start (frames)"),
            tr("The first frame's left-right matches are chosen by solving this many frames "
               "backwards in time, so that the objects' motion decides them and not only the "
               "epipolar lines. 0 = the paper's start (the best epipolar matches)."),
            &o.reverse_start_frames);
  f->addInt("commit_delay", tr("Decision delay (frames)"),
            tr("A frame is decided at the latest this many frames later (L); earlier when all "
               "hypotheses agree. Longer delays fix more mistakes and use more memory."),
            &o.commit_delay);

  f->addInt("refine_depth", tr("Refinement depth (frames)"),
            tr("Decided frames revisited for each new frame, to undo local mistakes (swapped "
               "blobs, switched identities, ghost tracks). 0 = the paper's plain search."),
            &o.refine_depth);
  f->addInt("refine_hold", tr("Refinement hold (frames)"),
            tr("Frames kept after their last revisit before they are written, so that a short "
               "ghost track can still be removed whole. Longer uses more memory."),
            &o.refine_hold);

  f->addSection(tr("Tracks out"));
  f->addBool("smooth_positions", tr("Smooth 3D positions"),
             tr("Reduces triangulation noise by smoothing each track's 3D positions as much as "
                "its own noise calls for (accurate tracks are left as they are). Image positions "
                "stay the blobs'."),
             &o.smooth_positions);
  f->addInt("bridge_max_gap", tr("Join gaps up to (frames)"),
            tr("Joins a track that ends with one that starts at most this many frames later when "
               "both continue each other's motion; the missing frames are interpolated and "
               "flagged. -1 = never join (joins give more complete tracks, and a wrong join makes "
               "both pieces wrong)."),
            &o.bridge_max_gap);
  f->addDouble("bridge_gate_ratio", tr("Join tolerance"),
               tr("How far the two pieces' extrapolations may disagree per frame of the gap, "
                  "relative to the motion threshold."),
               &o.bridge_gate_ratio);
  f->addInt("bridge_min_length", tr("Join only tracks of at least (points)"),
            tr("Short pieces are mostly ghosts and their velocity is unreliable."),
            &o.bridge_min_length);

  f->addSection(tr("Shared blobs"));
  f->addChoice<BlobSharing>(
      "blob_sharing", tr("Blobs shared by animals"),
      tr("Which blobs may stand for two animals at once: any (the paper; penalized), only "
         "those the detector marked merged, or none."),
      &o.blob_sharing,
      {{tr("any blob, penalized"), BlobSharing::kAny},
       {tr("only merged blobs"), BlobSharing::kMerged},
       {tr("none"), BlobSharing::kNone}});
  f->addDouble("merged_epipolar_margin_px", tr("Merged blob margin (px)"),
               tr("A blob the detector marked merged lies up to this far from the animals it "
                  "stands for: its pairings get this much more room on the epipolar line. "
                  "0 = as any blob."),
               &o.merged_epipolar_margin_px);
  f->addDouble("sharing_price", tr("Sharing price"),
               tr("Steers the proposals towards one animal per blob; 0 = the paper's plain "
                  "assignment."),
               &o.sharing_price);
  f->addInt("pricing_rounds", tr("Pricing rounds"),
            tr("How often the proposals are re-solved with raised prices for shared blobs."),
            &o.pricing_rounds);

  f->addSection(tr("Performance"));
  f->addInt("num_threads", tr("Threads"),
            tr("Worker threads; 0 = all cores. The result is the same for any number."),
            &o.num_threads);

  f->setValidator([this] { return problems(); });
  connect(f, &OptionsForm::edited, this, &ReconstructionOptionsPanel::updateEnabled);
  for (auto signal :
       {&Document::rigChanged, &Document::detectionsChanged, &Document::frameSourcesChanged}) {
    connect(document_, signal, f, &OptionsForm::revalidate);
  }
  updateEnabled();
}

RangeRerunOptions ReconstructionOptionsPanel::range() const {
  if (frames_ == Frames::kRange) return range_;
  return RangeRerunOptions();
}

std::vector<std::string> ReconstructionOptionsPanel::problems() const {
  std::vector<std::string> problems;
  if (const StereoRig* rig = document_->rig()) {
    problems = ValidateReconstructionRun(run_, *rig);
  } else {
    problems = run_.Validate();
    problems.push_back("no calibration is open: open a project or a calibration first");
  }
  if (frames_ == Frames::kRange) {
    for (const std::string& problem : range_.Validate()) problems.push_back(problem);
  }
  const bool has_images =
      document_->frameSource(View::kLeft) && document_->frameSource(View::kRight);
  if (detect_first_ && !has_images) {
    problems.push_back("blobs can be detected only in images: open the left and right images");
  }
  if (!detect_first_ && document_->detections(View::kLeft).frames.empty() &&
      document_->detections(View::kRight).frames.empty()) {
    problems.push_back(has_images ? "no detections are open: turn on 'Detect blobs first'"
                                  : "no detections are open: open the detections or the images");
  }
  return problems;
}

void ReconstructionOptionsPanel::updateEnabled() {
  const bool joint = run_.method == ReconstructionMethod::kJoint;
  // Every field but the run's own (method, frames, detection) sets an option
  // of the joint method, which the baselines do not use.
  static const QStringList kRunFields = {"method", "frames", "range_first", "range_last",
                                         "detect_first"};
  for (const QString& key : form()->keys()) {
    if (!kRunFields.contains(key)) form()->setFieldEnabled(key, joint);
  }
  form()->setFieldEnabled("range_first", frames_ == Frames::kRange);
  form()->setFieldEnabled("range_last", frames_ == Frames::kRange);
  form()->setFieldEnabled("detect_first",
                          document_->frameSource(View::kLeft) != nullptr || detect_first_);
}

}  // namespace swarmtrack
