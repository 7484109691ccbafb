#include "widgets/detection_options_panel.h"

#include "core/project/options_json.h"

#include <QComboBox>

namespace swarmtrack {

void DetectionOptionsPanel::setOptions(const DetectionOptions& options) {
  options_ = options;
  form()->reload();
}

DetectionOptionsPanel::DetectionOptionsPanel(QWidget* parent) : OptionsPanel(parent) {
  setObjectName("DetectionOptionsPanel");
  OptionsForm* f = form();
  // Every field from the options table (the same as the project file and
  // `swarmtrack detect`).
  f->addTable(DetectionOptionsTable(), &options_);

  f->setValidator([this] { return options_.Validate(); });
  connect(f, &OptionsForm::edited, this, &DetectionOptionsPanel::updateEnabled);
  updateEnabled();
}

void DetectionOptionsPanel::updateEnabled() {
  form()->setFieldEnabled("noise_factor", options_.threshold_mode == ThresholdMode::kAutomatic);
  form()->setFieldEnabled("threshold", options_.threshold_mode == ThresholdMode::kAbsolute);
  form()->setFieldEnabled("merged_area_factor", options_.mark_merged);
  form()->setFieldEnabled("typical_area", options_.mark_merged);
}

}  // namespace swarmtrack
