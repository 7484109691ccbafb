#include "widgets/detection_options_panel.h"

#include <QComboBox>

namespace swarmtrack {

void DetectionOptionsPanel::setOptions(const DetectionOptions& options) {
  options_ = options;
  form()->reload();
}

DetectionOptionsPanel::DetectionOptionsPanel(QWidget* parent) : OptionsPanel(parent) {
  setObjectName("DetectionOptionsPanel");
  OptionsForm* f = form();
  f->addSection(tr("Objects"));
  f->addChoice<Polarity>(
      "polarity", tr("Objects are"),
      tr("Whether the animals look darker than the background (backlit flies) or brighter "
         "(birds lit against a dark sky)."),
      &options_.polarity,
      {{tr("darker than the background"), Polarity::kDarkOnBright},
       {tr("brighter than the background"), Polarity::kBrightOnDark}});
  f->addInt("min_area", tr("Smallest blob (px)"),
            tr("Blobs with fewer pixels are dropped as noise."), &options_.min_area);
  f->addInt("max_area", tr("Largest blob (px)"),
            tr("Blobs with more pixels are dropped (shadows, the edge of the tank)."),
            &options_.max_area);
  f->addInt("opening_radius", tr("Opening radius (px)"),
            tr("Erodes then dilates the foreground by this radius to remove specks and thin "
               "bridges between animals; 0 = off."),
            &options_.opening_radius);

  f->addSection(tr("Background and threshold"));
  f->addInt("background_frames", tr("Background frames"),
            tr("How many frames, spread over the whole recording, make the median background "
               "image. More frames remove slow animals better but take longer."),
            &options_.background_frames);
  f->addChoice<ThresholdMode>(
      "threshold_mode", tr("Threshold"),
      tr("Automatic: a multiple of the image noise, measured per camera. Absolute: a fixed "
         "difference from the background in grey levels."),
      &options_.threshold_mode,
      {{tr("automatic, from the image noise"), ThresholdMode::kAutomatic},
       {tr("absolute, in grey levels"), ThresholdMode::kAbsolute}});
  f->addDouble("noise_factor", tr("Noise factor"),
               tr("The automatic threshold is this many times the noise level. Raise it when "
                  "noise is detected as animals, lower it when faint animals are missed."),
               &options_.noise_factor);
  f->addDouble("threshold", tr("Absolute threshold (grey levels)"),
               tr("A pixel is foreground when it differs from the background by at least this "
                  "much (0..255 for 8-bit images, 0..65535 for 16-bit)."),
               &options_.threshold);

  f->addSection(tr("Touching animals"));
  f->addBool("mark_merged", tr("Mark merged blobs"),
             tr("Marks blobs much larger than usual as two or more animals seen as one, so the "
                "reconstruction may give them to several tracks."),
             &options_.mark_merged);
  f->addDouble("merged_area_factor", tr("Merged when area is x typical"),
               tr("A blob is marked merged when its area is at least this many times the "
                  "typical blob area."),
               &options_.merged_area_factor);
  f->addDouble("typical_area", tr("Typical blob area (px)"),
               tr("The area of one animal's blob; 0 = the median of all blobs of the camera."),
               &options_.typical_area);

  f->addSection(tr("Frames"));
  f->addInt("first_frame", tr("First frame"), tr("The first frame to detect in, counted from 0."),
            &options_.first_frame);
  f->addInt("last_frame", tr("Last frame"),
            tr("The last frame to detect in, included; -1 = the end of the recording."),
            &options_.last_frame);
  f->addChoice<BadFramePolicy>(
      "bad_frames", tr("Unreadable frames"),
      tr("What a frame that cannot be read (a corrupt image, a video that ends early) does: "
         "stop the run with an error naming the file and the frame, or skip it (no detections "
         "in that camera's frame) and list it when the run ends."),
      &options_.bad_frames,
      {{tr("stop with an error"), BadFramePolicy::kFail},
       {tr("skip with a warning"), BadFramePolicy::kSkip}});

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
