#pragma once

#include "core/pipeline/reconstruction_run.h"
#include "core/tracks/range_rerun.h"
#include "widgets/panels/options_form.h"

namespace swarmtrack {

class Document;

// Tools > Reconstruct: a view of the Document's ReconstructionRunOptions
// (the method, the kinetic model, every ReconstructionOptions field with its
// default and a user's explanation, the checks after the run; valid edits go
// to the Document), plus the run's own choices: the frames to run on (all,
// or a range that replaces only the non-verified tracks there) and whether
// to detect blobs first. Validated through ValidateReconstructionRun against
// the document's rig, and through RangeRerunOptions::Validate.
class ReconstructionOptionsPanel : public OptionsPanel {
  Q_OBJECT

 public:
  enum class Frames { kAll, kRange };

  explicit ReconstructionOptionsPanel(Document* document, QWidget* parent = nullptr);

  // The frames to run on; first = 0, last = -1 (the end) for all frames.
  RangeRerunOptions range() const;
  // Detect blobs in the images (with the Detect options) before reconstructing.
  bool detectFirst() const { return detect_first_; }

 private:
  std::vector<std::string> problems() const;
  void updateEnabled();

  Document* document_;
  ReconstructionRunOptions fields_;  // the form's edit buffer (ViewDocumentOptions)
  Frames frames_ = Frames::kAll;
  RangeRerunOptions range_;
  bool detect_first_ = false;
};

}  // namespace swarmtrack
