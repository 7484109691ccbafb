#include "app/run_actions.h"

#include "app/resources_init.h"
#include "core/base/error.h"
#include "core/detection/detection_controller.h"
#include "core/io/video_source.h"
#include "core/pipeline/run_checks.h"
#include "core/pipeline/stereo_pipeline.h"
#include "widgets/document/document.h"
#include "widgets/document/document_commands.h"
#include "widgets/panels/detection_options_panel.h"
#include "widgets/panels/reconstruction_options_panel.h"
#include "widgets/panels/run_progress_widget.h"
#include "widgets/tasks/background_task.h"

#include <QAction>
#include <QDockWidget>
#include <QIcon>
#include <QKeySequence>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>
#include <QStringList>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <memory>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <utility>

namespace swarmtrack {
namespace {

// The document's image source, read from the worker thread while the image
// views keep reading it: forwarded when it allows concurrent reads (image
// sequences, memory), else opened a second time (a video decoder has state).
class SharedFrameSource : public FrameSource {
 public:
  explicit SharedFrameSource(std::shared_ptr<FrameSource> source)
      : FrameSource(source->path()), source_(std::move(source)) {}
  int FrameCount() const override { return source_->FrameCount(); }
  cv::Size FrameSize() const override { return source_->FrameSize(); }
  double Fps() const override { return source_->Fps(); }
  int Depth() const override { return source_->Depth(); }
  cv::Mat Frame(int index) override { return source_->Frame(index); }
  bool SupportsConcurrentReads() const override { return true; }

 private:
  std::shared_ptr<FrameSource> source_;
};

// The worker gives way to the GUI thread when the machine is busy (on Linux
// nice is per thread), so the window keeps answering within a frame.
void LowerWorkerPriority() { setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5); }

std::unique_ptr<FrameSource> WorkerSource(const std::shared_ptr<FrameSource>& source) {
  if (source->SupportsConcurrentReads()) return std::make_unique<SharedFrameSource>(source);
  return OpenFrameSource(source->path());
}

}  // namespace

// What the worker hands back; read in the GUI thread after it finished.
RunActions::RunActions(QMainWindow* window, Document* document)
    : QObject(window), window_(window), document_(document) {
  InitResources();  // the icons below

  detect_action_ = new QAction(QIcon(":/icons/detect.svg"), tr("&Detect..."), this);
  detect_action_->setObjectName("DetectAction");
  detect_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  detect_action_->setStatusTip(tr("Detect the blobs in both cameras' images"));
  reconstruct_action_ = new QAction(QIcon(":/icons/reconstruct.svg"), tr("&Reconstruct..."), this);
  reconstruct_action_->setObjectName("ReconstructAction");
  reconstruct_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reconstruct_action_->setStatusTip(tr("Reconstruct the 3D tracks from the detections"));
  cancel_action_ = new QAction(QIcon(":/icons/stop.svg"), tr("Cancel"), this);
  cancel_action_->setObjectName("CancelRunAction");
  cancel_action_->setToolTip(tr("Stop the run; the tracks stay as they were"));
  cancel_action_->setEnabled(false);
  connect(cancel_action_, &QAction::triggered, this, &RunActions::cancel);

  detection_panel_ = new DetectionOptionsPanel(document, window);
  detection_dock_ = new QDockWidget(tr("Detect"), window);
  detection_dock_->setObjectName("DetectDock");
  detection_dock_->setWidget(detection_panel_);
  reconstruction_panel_ = new ReconstructionOptionsPanel(document, window);
  reconstruction_dock_ = new QDockWidget(tr("Reconstruct"), window);
  reconstruction_dock_->setObjectName("ReconstructDock");
  reconstruction_dock_->setWidget(reconstruction_panel_);
  for (QDockWidget* dock : {detection_dock_, reconstruction_dock_}) {
    window->addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->hide();
  }
  // The checks after a run: shown until dismissed, not a passing status line.
  warnings_dock_ = new QDockWidget(tr("Run Checks"), window);
  warnings_dock_->setObjectName("RunChecksDock");
  auto* warnings_widget = new QWidget(warnings_dock_);
  auto* warnings_layout = new QVBoxLayout(warnings_widget);
  // Several warnings take more room than a dock has: they scroll.
  auto* scroll = new QScrollArea(warnings_widget);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumSize(440, 130);
  warnings_label_ = new QLabel(scroll);
  warnings_label_->setObjectName("RunChecksText");
  warnings_label_->setWordWrap(true);
  warnings_label_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  warnings_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  scroll->setWidget(warnings_label_);
  auto* dismiss = new QPushButton(tr("&Dismiss"), warnings_widget);
  dismiss->setObjectName("RunChecksDismiss");
  warnings_layout->addWidget(scroll, 1);
  warnings_layout->addWidget(dismiss, 0, Qt::AlignRight);
  warnings_dock_->setWidget(warnings_widget);
  window->addDockWidget(Qt::BottomDockWidgetArea, warnings_dock_);
  warnings_dock_->hide();
  connect(dismiss, &QPushButton::clicked, warnings_dock_, &QDockWidget::hide);
  connect(detect_action_, &QAction::triggered, this, [this] { showPanel(detection_dock_); });
  connect(reconstruct_action_, &QAction::triggered, this,
          [this] { showPanel(reconstruction_dock_); });
  connect(detection_panel_, &OptionsPanel::runRequested, this,
          &RunActions::startDetectionFromPanel);
  connect(reconstruction_panel_, &OptionsPanel::runRequested, this,
          &RunActions::startReconstructionFromPanel);

  if (QMenu* tools = window->menuBar()->findChild<QMenu*>("ToolsMenu")) {
    tools->addAction(detect_action_);
    tools->addAction(reconstruct_action_);
    tools->addAction(cancel_action_);
  }
  progress_ = new RunProgressWidget(cancel_action_, window->statusBar());
  window->statusBar()->addPermanentWidget(progress_);
  createTask();
  connect(document_, &Document::frameSourcesChanged, this, &RunActions::updateActions);
  // A run of the previous project must not put its result into the next one.
  connect(document_, &Document::aboutToReplaceContents, this, &RunActions::discardRun);
  updateActions();
}

void RunActions::createTask() {
  task_ = new BackgroundTask(this);
  connect(task_, &BackgroundTask::finished, this, &RunActions::finished);
  connect(task_, &BackgroundTask::progress, progress_, &RunProgressWidget::report);
  connect(task_, &BackgroundTask::progress, this,
          [this](const QString& stage, qint64 done, qint64 total) {
            emit progress(stage, done, total);
          });
}

void RunActions::discardRun() {
  if (!task_->isRunning()) return;
  // Deleting the task cancels and waits, and drops its end still queued for
  // the GUI thread, so the stopped run's result never arrives.
  delete task_;
  createTask();
  result_.reset();
  progress_->end();
  updateActions();
  window_->statusBar()->showMessage(tr("%1 stopped: another project was opened.").arg(title_),
                                    8000);
  emit runFinished(RunStatus::kCancelled);
}

RunActions::~RunActions() {
  // The worker may still read the document's sources: stop it first.
  task_->cancel();
  task_->wait();
}

bool RunActions::isRunning() const { return task_->isRunning(); }

void RunActions::cancel() {
  if (!task_->isRunning()) return;
  task_->cancel();
  cancel_action_->setEnabled(false);
  window_->statusBar()->showMessage(tr("Stopping the run..."));
}

void RunActions::showPanel(QDockWidget* dock) {
  if (dock->isFloating() || !dock->isVisible()) {
    if (QDockWidget* table = window_->findChild<QDockWidget*>("TrackTableDock")) {
      if (window_->dockWidgetArea(table) == Qt::RightDockWidgetArea && dock != table) {
        window_->tabifyDockWidget(table, dock);
      }
    }
  }
  dock->show();
  dock->raise();
}

void RunActions::updateActions() {
  const bool running = task_->isRunning();
  detection_panel_->setRunning(running);
  reconstruction_panel_->setRunning(running);
  cancel_action_->setEnabled(running);
}

bool RunActions::startTask(
    const QString& title, std::shared_ptr<PipelineResult> result,
    std::function<RunStatus(const ProgressCallback&, const StopToken&)> work) {
  if (task_->isRunning()) {
    showError(tr("A run is going"),
              tr("%1 cannot start while another run goes. Cancel it first.").arg(title));
    return false;
  }
  if (document_->isReadOnly()) {
    showError(tr("Cannot run %1").arg(title), document_->readOnlyText());
    return false;
  }
  result_ = std::move(result);
  title_ = title;
  task_->start(std::move(work));
  progress_->begin(title);
  updateActions();
  window_->statusBar()->showMessage(tr("%1 runs in the background...").arg(title));
  emit runStarted();
  return true;
}

// The panels are views of the Document's options, so a run from a panel
// takes the Document's.
bool RunActions::startDetectionFromPanel() { return startDetection(document_->detectionOptions()); }

int RunActions::HandEditsSinceLastRun(const QUndoStack* stack) {
  int edits = 0;
  for (int i = stack->index() - 1; i >= 0; --i) {
    const QUndoCommand* command = stack->command(i);
    if (dynamic_cast<const ReplaceTracksCommand*>(command)) break;  // a run or an import
    if (dynamic_cast<const TrackEditCommand*>(command)) ++edits;
  }
  return edits;
}

bool RunActions::startReconstructionFromPanel() {
  // A run over every frame replaces the unverified tracks, and with them the
  // corrections made by hand: say so before, not after.
  const int edits = HandEditsSinceLastRun(document_->undoStack());
  const RangeRerunOptions range = reconstruction_panel_->range();
  if (edits > 0 && range.first == 0 && range.last < 0 && !isRunning()) {
    QMessageBox box(QMessageBox::Question, tr("Reconstruct All Frames"),
                    tr("Reconstructing all frames replaces the tracks, and with them %n edit(s) "
                       "made by hand since the last run.",
                       nullptr, edits),
                    QMessageBox::Cancel, window_);
    box.setObjectName("ReplaceEditsDialog");
    box.setInformativeText(
        tr("Verified tracks are kept: mark the ones you checked with Tracks > Mark Verified (V) "
           "first. Edit > Undo brings the current tracks back after the run."));
    QPushButton* run = box.addButton(tr("&Reconstruct"), QMessageBox::AcceptRole);
    run->setObjectName("ReconstructButton");
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    if (box.clickedButton() != run) return false;
  }
  return startReconstruction(document_->reconstructionOptions(), reconstruction_panel_->range(),
                             reconstruction_panel_->detectFirst(), document_->detectionOptions());
}

bool RunActions::reconstructWithDefaults() {
  const bool images = document_->frameSource(View::kLeft) && document_->frameSource(View::kRight);
  return startReconstruction(ReconstructionRunOptions(), RangeRerunOptions(), images,
                             DetectionOptions());
}

bool RunActions::startDetection(const DetectionOptions& options) {
  const std::vector<std::string> problems = options.Validate();
  std::shared_ptr<FrameSource> left = document_->sharedFrameSource(View::kLeft);
  std::shared_ptr<FrameSource> right = document_->sharedFrameSource(View::kRight);
  if (!problems.empty() || !left || !right) {
    showError(tr("Cannot detect"), !problems.empty()
                                       ? QString::fromStdString(problems.front())
                                       : tr("Detection needs the left and right images: open a "
                                            "project with images first."));
    return false;
  }
  PipelineRequest request;
  request.detect = true;
  request.detection = options;
  request.reconstruction.checks = document_->reconstructionOptions().checks;
  return startPipeline(tr("Detect"), request, std::move(left), std::move(right));
}

bool RunActions::startReconstruction(const ReconstructionRunOptions& options,
                                     const RangeRerunOptions& range, bool detect_first,
                                     const DetectionOptions& detection) {
  QString problem;
  std::shared_ptr<FrameSource> left_source = document_->sharedFrameSource(View::kLeft);
  std::shared_ptr<FrameSource> right_source = document_->sharedFrameSource(View::kRight);
  if (!document_->rig()) {
    problem = tr("Reconstruction needs a calibration: open a project or a calibration first.");
  } else if (detect_first && (!left_source || !right_source)) {
    problem = tr("Blobs can be detected only in images: open a project with images first.");
  } else {
    std::vector<std::string> problems = ValidateReconstructionRun(options, *document_->rig());
    for (const std::string& p : range.Validate()) problems.push_back(p);
    if (detect_first) {
      for (const std::string& p : detection.Validate()) problems.push_back(p);
    }
    if (!problems.empty()) problem = QString::fromStdString(problems.front());
  }
  if (!problem.isEmpty()) {
    showError(tr("Cannot reconstruct"), problem);
    return false;
  }
  PipelineRequest request;
  request.detect = detect_first;
  request.detection = detection;
  request.reconstruct = true;
  request.reconstruction = options;
  request.range = range;
  return startPipeline(tr("Reconstruct"), request, std::move(left_source), std::move(right_source));
}

bool RunActions::startPipeline(const QString& title, const PipelineRequest& request,
                               std::shared_ptr<FrameSource> left_images,
                               std::shared_ptr<FrameSource> right_images) {
  auto result = std::make_shared<PipelineResult>();
  // Copies: the document may change while the worker runs.
  std::optional<StereoRig> rig;
  if (document_->rig()) rig = *document_->rig();
  return startTask(
      title, result,
      [request, rig, left = document_->detections(View::kLeft),
       right = document_->detections(View::kRight), tracks = document_->tracks(), left_images,
       right_images, result](const ProgressCallback& progress, const StopToken& stop) {
        LowerWorkerPriority();
        std::optional<StereoSource> images;
        if (request.detect) {
          images.emplace(WorkerSource(left_images), WorkerSource(right_images));
        }
        PipelineInput input;
        input.rig = rig ? &*rig : nullptr;
        input.images = images ? &*images : nullptr;
        input.left = &left;
        input.right = &right;
        input.tracks = &tracks;
        return RunPipeline(request, input, result.get(), progress, stop);
      });
}

void RunActions::finished(RunStatus status, const QString& error) {
  progress_->end();
  const std::shared_ptr<PipelineResult> result = std::move(result_);
  updateActions();
  if (status == RunStatus::kFailed) {
    window_->statusBar()->showMessage(tr("%1 failed; nothing was changed.").arg(title_), 8000);
    showError(tr("%1 failed").arg(title_),
              tr("%1 failed:\n\n%2\n\nNothing was changed.").arg(title_, error));
  } else if (status == RunStatus::kCancelled) {
    window_->statusBar()->showMessage(tr("%1 cancelled; the tracks stay as they were.").arg(title_),
                                      8000);
  } else {
    if (result->detected) {
      document_->loadDetections(View::kLeft, std::move(result->left));
      document_->loadDetections(View::kRight, std::move(result->right));
    }
    if (result->reconstructed) {
      const int count = static_cast<int>(result->tracks.size());
      document_->replaceTracks(std::move(result->tracks), tr("Reconstruct"));
      QString message = tr("Reconstructed: %n track(s).", nullptr, count);
      if (result->excluded_detections > 0) {
        message += ' ' + tr("%n detection(s) of verified tracks were left out.", nullptr,
                            static_cast<int>(result->excluded_detections));
      }
      window_->statusBar()->showMessage(message, 8000);
      emit tracksReplaced();
    } else if (result->detected) {
      window_->statusBar()->showMessage(tr("Detected %1 blobs on the left, %2 on the right.")
                                            .arg(document_->detections(View::kLeft).TotalCount())
                                            .arg(document_->detections(View::kRight).TotalCount()),
                                        8000);
    }
    if (!result->skipped.empty()) showSkippedFrames(result->skipped);
    showWarnings(result->warnings);
  }
  emit runFinished(status);
}

void RunActions::showWarnings(const std::vector<RunWarning>& warnings) {
  if (warnings.empty()) {
    warnings_dock_->hide();  // the previous run's warnings no longer hold
    return;
  }
  QString text = "<p>" +
                 tr("%1 looks wrong in %n way(s); the result is in, but check it:", nullptr,
                    static_cast<int>(warnings.size()))
                     .arg(title_) +
                 "</p><ul>";
  for (const RunWarning& warning : warnings) {
    text += "<li>" + QString::fromStdString(warning.message).toHtmlEscaped() + "</li>";
  }
  text += "</ul>";
  warnings_label_->setText(text);
  warnings_dock_->show();
  warnings_dock_->raise();
  window_->statusBar()->showMessage(tr("%1: see Run Checks.").arg(title_), 8000);
}

void RunActions::showSkippedFrames(const std::vector<SkippedFrame>& skipped) {
  // A video that ends early skips every later frame: list the first few.
  constexpr size_t kListed = 10;
  QStringList reasons;
  for (size_t k = 0; k < std::min(skipped.size(), kListed); ++k) {
    reasons << QString::fromStdString(skipped[k].reason);
  }
  if (skipped.size() > kListed) reasons << QStringLiteral("...");
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Unreadable frames skipped"),
                              tr("%n frame(s) could not be read and have no detections:", nullptr,
                                 static_cast<int>(skipped.size())),
                              QMessageBox::Ok, window_);
  box->setObjectName("SkippedFramesDialog");
  box->setInformativeText(reasons.join('\n'));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
}

void RunActions::showError(const QString& title, const QString& message) {
  // Window-modal and non-blocking, like the loaders' errors.
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, window_);
  box->setObjectName("ErrorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
}

}  // namespace swarmtrack
