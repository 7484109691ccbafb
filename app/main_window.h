#pragma once

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/geometry/stereo_rig.h"
#include "widgets/tasks/file_read_task.h"

#include <QMainWindow>
#include <QPointer>
#include <QProgressDialog>
#include <QStatusBar>

#include <functional>
#include <optional>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QSplitter;
class QUndoStack;

namespace swarmtrack {

class BackgroundTask;
class CalibrationWizard;
class Document;
class ProjectActions;
class EditActions;
class ReviewActions;
class RigDisplay;
class RunActions;
class SceneView;
class StatisticsPanel;
class StereoViewPanel;
class TimelinePanel;
class TrackDisplay;
class TrackTablePanel;

// The SwarmTrack workspace: the stereo image views and the 3D view in the
// centre, the timeline and the track table in docks. One Document holds the
// data; every view watches it. The 3D view sits beside the image views when
// the centre is wide enough for both at a working size, and below them when
// it is not (the default 1280x800 window), so the image views never shrink
// to slivers.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return document_; }
  SceneView* sceneView() const { return scene_view_; }
  StereoViewPanel* stereoViews() const { return stereo_views_; }
  TrackDisplay* trackDisplay() const { return track_display_; }
  RigDisplay* rigDisplay() const { return rig_display_; }
  TimelinePanel* timeline() const { return timeline_; }
  TrackTablePanel* trackTable() const { return track_table_; }
  StatisticsPanel* statistics() const { return statistics_; }
  // The Review and Evaluation docks and their actions.
  ReviewActions* reviewActions() const { return review_actions_; }
  QDockWidget* statisticsDock() const { return statistics_dock_; }
  RunActions* runActions() const { return run_actions_; }
  EditActions* editActions() const { return edit_actions_; }
  // File > Open/Save Project, Export, Import Tracks, autosave and recovery.
  ProjectActions* projectActions() const { return project_actions_; }
  // Reads files off the GUI thread, with the status bar's busy bar and Cancel.
  FileReadTask* fileReads() const { return file_reads_; }
  QUndoStack* undoStack() const;

  // Reads `path` with `reader` on a worker (FileReadTask::read): the window
  // stays responsive and Cancel leaves everything as it was. On an error
  // shows it ("Could not <what>") and returns nullopt; a cancelled read
  // returns nullopt quietly.
  template <typename T>
  std::optional<T> readFile(const QString& what, const QString& path, std::function<T()> reader);

  // "SwarmTrack 0.1.0" plus the Qt, VTK and OpenCV versions in use.
  static QString versionReport();

  // What Open Calibration does with the tracks there are, made with the
  // previous rig.
  enum class RigTracks {
    kAsk,            // a question with both choices and Cancel
    kRetriangulate,  // keep them, their 3D positions made again from their pixels
    kClear,          // remove them
  };

  // Loaders: on bad input they show an error dialog naming the file and the
  // problem, leave the document as it was and return false.
  // Open Calibration (and the wizard's "Use it"): reads the rig, then applyRig().
  bool openCalibration(const QString& path, RigTracks tracks = RigTracks::kAsk);
  // A rig for the current project. One that does not fit the images (size
  // per camera) is refused with the CLI's message and nothing changes. One
  // that fits is one undoable step (the project is modified), with the
  // tracks re-triangulated or cleared as `tracks` says or the user answers;
  // false when cancelled.
  bool applyRig(StereoRig rig, const QString& path, RigTracks tracks = RigTracks::kAsk);
  // Tools > Calibrate Cameras...: a modeless wizard that knows the project (its
  // images, its folder as the default place of the rig); a rig it saves can
  // be loaded into the project at once (applyRig).
  CalibrationWizard* showCalibrationWizard();
  bool openTracks(const QString& path);
  bool openGroundTruth(const QString& path);
  bool openDetections(View view, const QString& path);
  // The refusal of a rig that does not fit (error dialog, nothing changed).
  void showRigMismatch(const QString& rig_path, const Error& mismatch);
  // Left and right videos or image folders plus a calibration, all or nothing.
  bool openProject(const QString& left_source, const QString& right_source,
                   const QString& calibration);
  // A simulation folder (formats.md): rig, frames, detections and ground
  // truth. Until a reconstruction has run, the ground truth is also shown as
  // the tracks, and the title says so.
  bool openSimulationFolder(const QString& dir);
  // Generates the built-in demo on first use (in a worker thread, with a
  // progress dialog and Cancel), then opens it. demoOpened() tells the end.
  void openDemo();
  // Where the demo is generated: the command line's DefaultDemoDirectory().
  static QString demoDirectory();

  // Shown above the views while the project is read-only (its rig does not
  // fit its images).
  QLabel* readOnlyBanner() const { return read_only_banner_; }
  // The splitter between the image views and the 3D view.
  QSplitter* centralSplitter() const { return central_splitter_; }
  // Below this central width the 3D view goes under the image views: two
  // image views of 400 px and a 3D view of 400 px side by side.
  static constexpr int kSideBySideWidth = 3 * 400 + 12;

  // The name in the title ("Untitled" when empty); the [*] mark follows
  // ProjectActions::isModified().
  void setProjectName(const QString& name);
  void updateWindowTitle();
  // kind: "project", "calibration", "tracks", ... (the Open Recent menu).
  void addRecentFile(const QString& kind, const QString& path);

 signals:
  void demoOpened(bool ok);

 public slots:
  void showAbout();

 protected:
  void closeEvent(QCloseEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void createCentralWidgets();
  void createDocks();
  void createMenus();
  void createViewMenu(QMenu* menu);
  void restoreSettings();
  void saveSettings() const;
  void updateVolume();
  void updateStatus();
  void updateReadOnlyBanner();
  // Side by side or stacked, from the central widget's width.
  void updateCentralOrientation();
  // The folder a new rig is best saved in: the project's, else its images'.
  QString projectFolder() const;
  // Runs a loader; on an exception shows the error and returns false.
  bool tryLoad(const QString& what, const QString& path, const std::function<void()>& load);
  // The error of a load that failed, in the status bar and a dialog.
  void showLoadError(const QString& what, const QString& path, const QString& problem);
  void showError(const QString& title, const QString& message);
  void rebuildRecentMenu();
  void newProjectDialog();
  void demoFinished(RunStatus status, const QString& error);

  Document* document_ = nullptr;
  SceneView* scene_view_ = nullptr;
  StereoViewPanel* stereo_views_ = nullptr;
  QLabel* read_only_banner_ = nullptr;
  QSplitter* central_splitter_ = nullptr;
  TrackDisplay* track_display_ = nullptr;
  RigDisplay* rig_display_ = nullptr;
  TimelinePanel* timeline_ = nullptr;
  TrackTablePanel* track_table_ = nullptr;
  QDockWidget* timeline_dock_ = nullptr;
  QDockWidget* table_dock_ = nullptr;
  StatisticsPanel* statistics_ = nullptr;
  QDockWidget* statistics_dock_ = nullptr;
  RunActions* run_actions_ = nullptr;
  // The simulation folder whose ground truth is shown as the tracks, until
  // a run's result replaces them.
  QString truth_folder_;
  ReviewActions* review_actions_ = nullptr;
  EditActions* edit_actions_ = nullptr;
  ProjectActions* project_actions_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QString project_name_;
  BackgroundTask* demo_task_ = nullptr;
  QPointer<QProgressDialog> demo_dialog_;
  FileReadTask* file_reads_ = nullptr;
};

template <typename T>
std::optional<T> MainWindow::readFile(const QString& what, const QString& path,
                                      std::function<T()> reader) {
  QString problem;
  std::optional<T> result = file_reads_->read<T>(path, std::move(reader), &problem);
  if (!result && !problem.isEmpty()) showLoadError(what, path, problem);
  if (!result && problem.isEmpty()) {
    statusBar()->showMessage(tr("Stopped reading %1; nothing was changed.").arg(path), 5000);
  }
  return result;
}

}  // namespace swarmtrack
