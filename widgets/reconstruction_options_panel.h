#pragma once

#include "core/pipeline/reconstruction_run.h"
#include "core/tracks/range_rerun.h"
#include "widgets/options_form.h"

namespace swarmtrack {

class Document;

// Tools > Reconstruct: the method (joint or a baseline), the kinetic model,
// every ReconstructionOptions field with its default and a user's
// explanation, the frames to run on (all, or a range that replaces only the
// non-verified tracks there), and whether to detect blobs first. Validated
// through ValidateReconstructionRun against the document's rig, and through
// RangeRerunOptions::Validate.
class ReconstructionOptionsPanel : public OptionsPanel {
  Q_OBJECT

 public:
  enum class Frames { kAll, kRange };

  explicit ReconstructionOptionsPanel(Document* document, QWidget* parent = nullptr);

  const ReconstructionRunOptions& runOptions() const { return run_; }
  // E.g. from an opened project; the fields show them.
  void setRunOptions(const ReconstructionRunOptions& options);
  // The frames to run on; first = 0, last = -1 (the end) for all frames.
  RangeRerunOptions range() const;
  // Detect blobs in the images (with the Detect options) before reconstructing.
  bool detectFirst() const { return detect_first_; }

 private:
  std::vector<std::string> problems() const;
  void updateEnabled();

  Document* document_;
  ReconstructionRunOptions run_;
  Frames frames_ = Frames::kAll;
  RangeRerunOptions range_;
  bool detect_first_ = false;
};

}  // namespace swarmtrack
