#pragma once

#include "core/detection/blob_detector.h"
#include "widgets/panels/options_form.h"

namespace swarmtrack {

class Document;

// Tools > Detect: a view of the Document's DetectionOptions, every field with
// its default, explained in a user's words, validated through
// DetectionOptions::Validate(); valid edits go to the Document.
class DetectionOptionsPanel : public OptionsPanel {
  Q_OBJECT

 public:
  explicit DetectionOptionsPanel(Document* document, QWidget* parent = nullptr);

 private:
  void updateEnabled();

  DetectionOptions fields_;  // the form's edit buffer (ViewDocumentOptions)
};

}  // namespace swarmtrack
