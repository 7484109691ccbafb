#include "widgets/panels/detection_options_panel.h"

#include "core/project/options_json.h"
#include "widgets/panels/document_options_view.h"

#include <QComboBox>

namespace swarmtrack {

DetectionOptionsPanel::DetectionOptionsPanel(Document* document, QWidget* parent)
    : OptionsPanel(parent) {
  setObjectName("DetectionOptionsPanel");
  OptionsForm* f = form();
  // Every field from the options table (the same as the project file and
  // `swarmtrack detect`).
  f->addTable(DetectionOptionsTable(), &fields_);

  f->setValidator([this] { return fields_.Validate(); });
  connect(f, &OptionsForm::edited, this, &DetectionOptionsPanel::updateEnabled);
  ViewDocumentOptions<DetectionOptions>(
      this, document, &fields_, DetectionOptionsTable(), &Document::detectionOptions,
      &Document::setDetectionOptions, &Document::detectionOptionsChanged,
      [](const DetectionOptions& options) { return options.Validate(); });
  connect(document, &Document::detectionOptionsChanged, this,
          &DetectionOptionsPanel::updateEnabled);
  updateEnabled();
}

void DetectionOptionsPanel::updateEnabled() {
  form()->setFieldEnabled("noise_factor", fields_.threshold_mode == ThresholdMode::kAutomatic);
  form()->setFieldEnabled("threshold", fields_.threshold_mode == ThresholdMode::kAbsolute);
  form()->setFieldEnabled("merged_area_factor", fields_.mark_merged);
  form()->setFieldEnabled("typical_area", fields_.mark_merged);
}

}  // namespace swarmtrack
