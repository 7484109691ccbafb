#include "widgets/panels/reconstruction_options_panel.h"

#include "core/project/options_json.h"
#include "widgets/document/document.h"
#include "widgets/panels/document_options_view.h"

namespace swarmtrack {

ReconstructionOptionsPanel::ReconstructionOptionsPanel(Document* document, QWidget* parent)
    : OptionsPanel(parent), document_(document) {
  setObjectName("ReconstructionOptionsPanel");
  OptionsForm* f = form();

  // What to run on: the panel's own choices, not options of a method.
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

  // The method and every option of the joint method, from the options tables
  // (the same as the project file and `swarmtrack reconstruct`).
  f->addTable(ReconstructionRunOptionsTable(), &fields_);
  f->addTable(ReconstructionOptionsTable(), &fields_.joint);
  f->addTable(RunCheckOptionsTable(), &fields_.checks);

  f->setValidator([this] { return problems(); });
  connect(f, &OptionsForm::edited, this, &ReconstructionOptionsPanel::updateEnabled);
  // The options alone decide whether an edit reaches the Document; the rig,
  // the inputs and the range only decide whether Run is possible.
  ViewDocumentOptions<ReconstructionRunOptions>(
      this, document_, &fields_, ReconstructionRunOptionsTable(), &Document::reconstructionOptions,
      &Document::setReconstructionOptions, &Document::reconstructionOptionsChanged,
      [](const ReconstructionRunOptions& options) { return options.Validate(); });
  connect(document_, &Document::reconstructionOptionsChanged, this,
          &ReconstructionOptionsPanel::updateEnabled);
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
    problems = ValidateReconstructionRun(fields_, *rig);
  } else {
    problems = fields_.Validate();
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
  const bool joint = fields_.method == ReconstructionMethod::kJoint;
  // Every field but the run's own (method, frames, detection, checks) sets
  // an option of the joint method, which the baselines do not use.
  static const QStringList kRunFields = [] {
    QStringList fields = {"method", "frames", "range_first", "range_last", "detect_first"};
    for (const std::string& key : RunCheckOptionsTable().Keys()) {
      fields << QString::fromStdString(key);
    }
    return fields;
  }();
  for (const QString& key : form()->keys()) {
    if (!kRunFields.contains(key)) form()->setFieldEnabled(key, joint);
  }
  form()->setFieldEnabled("range_first", frames_ == Frames::kRange);
  form()->setFieldEnabled("range_last", frames_ == Frames::kRange);
  form()->setFieldEnabled("detect_first",
                          document_->frameSource(View::kLeft) != nullptr || detect_first_);
}

}  // namespace swarmtrack
