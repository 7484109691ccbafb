#pragma once

#include "core/detection/blob_detector.h"
#include "widgets/options_form.h"

namespace swarmtrack {

// Tools > Detect: every DetectionOptions field with its default, explained
// in a user's words, validated through DetectionOptions::Validate().
class DetectionOptionsPanel : public OptionsPanel {
  Q_OBJECT

 public:
  explicit DetectionOptionsPanel(QWidget* parent = nullptr);

  const DetectionOptions& options() const { return options_; }
  // E.g. from an opened project; the fields show them.
  void setOptions(const DetectionOptions& options);

 private:
  void updateEnabled();

  DetectionOptions options_;
};

}  // namespace swarmtrack
