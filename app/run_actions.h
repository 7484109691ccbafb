#pragma once

#include "core/base/progress.h"
#include "core/detection/blob_detector.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/pipeline/run_checks.h"
#include "core/pipeline/stereo_pipeline.h"
#include "core/tracks/range_rerun.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <vector>

class QAction;
class QUndoStack;
class QDockWidget;
class QLabel;
class QMainWindow;

namespace swarmtrack {

class BackgroundTask;
class DetectionOptionsPanel;
class Document;
class ReconstructionOptionsPanel;
class RunProgressWidget;

// Tools > Detect... and Tools > Reconstruct...: the parameters panels (docks),
// the runs in a worker thread with the status bar's progress widget and
// Cancel, and the results put into the Document: detections replace the
// loaded ones, tracks are replaced as one undoable step. A cancelled or
// failed run changes nothing; failures show a dialog naming the problem.
class RunActions : public QObject {
  Q_OBJECT

 public:
  // Adds the actions to the window's "ToolsMenu" and the progress widget to
  // its status bar.
  RunActions(QMainWindow* window, Document* document);
  ~RunActions() override;

  QAction* detectAction() const { return detect_action_; }
  QAction* reconstructAction() const { return reconstruct_action_; }
  QAction* cancelAction() const { return cancel_action_; }
  DetectionOptionsPanel* detectionPanel() const { return detection_panel_; }
  ReconstructionOptionsPanel* reconstructionPanel() const { return reconstruction_panel_; }
  QDockWidget* detectionDock() const { return detection_dock_; }
  QDockWidget* reconstructionDock() const { return reconstruction_dock_; }
  // The checks of the last run (core/pipeline/run_checks.h), until dismissed.
  QDockWidget* runChecksDock() const { return warnings_dock_; }
  RunProgressWidget* progressWidget() const { return progress_; }
  bool isRunning() const;

  // Start a run in the background; false (and an error dialog) when a run
  // goes already or the document lacks its input. Detection needs both
  // image sources; reconstruction needs a rig and detections, or images and
  // detect_first.
  bool startDetection(const DetectionOptions& options);
  bool startReconstruction(const ReconstructionRunOptions& options, const RangeRerunOptions& range,
                           bool detect_first, const DetectionOptions& detection);
  // The panels' current choices.
  bool startDetectionFromPanel();
  bool startReconstructionFromPanel();
  // Track edits (split, merge, a moved point, ...) on the undo stack since
  // the tracks were last replaced (a run, an import); a full re-run loses them.
  static int HandEditsSinceLastRun(const QUndoStack* stack);
  // The main job of `swarmtrack demo` on what is open: detection (when the
  // images are open) and the joint reconstruction, all with default options.
  bool reconstructWithDefaults();

 public slots:
  void cancel();
  // Stops a running run and drops its result, at once (the project is being
  // replaced); runFinished(kCancelled) follows.
  void discardRun();

 signals:
  void runStarted();
  // Every progress report of the run (stage as the controllers name it).
  void progress(const QString& stage, qint64 done, qint64 total);
  // After the result is in the document (or not, when cancelled or failed).
  void runFinished(swarmtrack::RunStatus status);
  // A reconstruction's tracks replaced the document's.
  void tracksReplaced();

 private:
  // A fresh task_, connected to this and the progress widget.
  void createTask();
  // Runs the pipeline (core/pipeline/stereo_pipeline.h) on copies of the
  // Document's inputs, in the background.
  bool startPipeline(const QString& title, const PipelineRequest& request,
                     std::shared_ptr<FrameSource> left_images,
                     std::shared_ptr<FrameSource> right_images);
  bool startTask(const QString& title, std::shared_ptr<PipelineResult> result,
                 std::function<RunStatus(const ProgressCallback&, const StopToken&)> work);
  void finished(RunStatus status, const QString& error);
  void showError(const QString& title, const QString& message);
  // The run's warnings in the Run Checks dock; hides it when there are none.
  void showWarnings(const std::vector<RunWarning>& warnings);
  // A non-blocking warning listing the frames a run skipped.
  void showSkippedFrames(const std::vector<SkippedFrame>& skipped);
  void showPanel(QDockWidget* dock);
  void updateActions();

  QMainWindow* window_;
  Document* document_;
  BackgroundTask* task_ = nullptr;
  QAction* detect_action_ = nullptr;
  QAction* reconstruct_action_ = nullptr;
  QAction* cancel_action_ = nullptr;
  DetectionOptionsPanel* detection_panel_ = nullptr;
  ReconstructionOptionsPanel* reconstruction_panel_ = nullptr;
  QDockWidget* detection_dock_ = nullptr;
  QDockWidget* reconstruction_dock_ = nullptr;
  QDockWidget* warnings_dock_ = nullptr;
  QLabel* warnings_label_ = nullptr;
  RunProgressWidget* progress_ = nullptr;
  std::shared_ptr<PipelineResult> result_;
  QString title_;
};

}  // namespace swarmtrack
