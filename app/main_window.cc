#include "app/main_window.h"

#include "app/calibration_wizard.h"
#include "app/edit_actions.h"
#include "app/main_toolbar.h"
#include "app/preferences_dialog.h"
#include "app/project_actions.h"
#include "app/resources_init.h"
#include "app/run_actions.h"
#include "app/version.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"
#include "core/project/project.h"
#include "core/project/rig_fit.h"
#include "core/simulation/demo_dataset.h"
#include "core/tracks/track_retriangulation.h"
#include "core/tracks/tracks_csv.h"
#include "widgets/document/document.h"
#include "widgets/document/document_commands.h"
#include "widgets/document/error_text.h"
#include "widgets/document/local_path.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/panels/review_actions.h"
#include "widgets/panels/statistics_panel.h"
#include "widgets/panels/timeline_panel.h"
#include "widgets/panels/track_table_panel.h"
#include "widgets/scene/rig_display.h"
#include "widgets/scene/scene_view.h"
#include "widgets/scene/track_display.h"
#include "widgets/tasks/background_task.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QIcon>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QMap>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>
#include <QVBoxLayout>
#include <opencv2/core/version.hpp>
#include <vtkVersion.h>

namespace swarmtrack {
namespace {
constexpr const char* kGeometryKey = "mainWindow/geometry";
constexpr const char* kStateKey = "mainWindow/state";
constexpr const char* kRecentKey = "mainWindow/recentFiles";
constexpr const char* kDimUnselectedKey = "view3d/dimUnselected";
constexpr int kMaxRecentFiles = 10;

QString ToQString(const std::string& text) { return QString::fromStdString(text); }

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  InitResources();
  setWindowIcon(QIcon(":/swarmtrack.svg"));
  document_ = new Document(this);
  file_reads_ = new FileReadTask(statusBar(), this);
  createCentralWidgets();
  createDocks();
  createMenus();
  // Tools > Detect and Reconstruct, run in the background (issue 7).
  run_actions_ = new RunActions(this, document_);
  connect(run_actions_, &RunActions::tracksReplaced, this, [this] {
    if (truth_folder_.isEmpty()) return;  // the title said the tracks were the ground truth
    project_name_ = truth_folder_;
    truth_folder_.clear();
    updateWindowTitle();
  });
  // The review queue, next/previous suspicious and evaluation (issue 8).
  review_actions_ = new ReviewActions(this, document_);
  // Undo/Redo, the Tracks menu, point editing (issue 8).
  edit_actions_ = new EditActions(this, document_, stereo_views_);
  connect(document_, &Document::currentFrameChanged, this, &MainWindow::updateStatus);
  connect(document_, &Document::selectionChanged, this, &MainWindow::updateStatus);
  connect(document_, &Document::tracksChanged, this, [this] {
    updateVolume();
    updateStatus();
  });
  connect(document_, &Document::tracksEdited, this, &MainWindow::updateStatus);
  connect(document_, &Document::groundTruthChanged, this, &MainWindow::updateVolume);
  connect(document_, &Document::rigChanged, this, [this] {
    scene_view_->setUnits(document_->rig() ? ToQString(document_->rig()->units) : QString());
  });
  connect(document_, &Document::readOnlyChanged, this, &MainWindow::updateReadOnlyBanner);
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateWindowTitle);
  updateWindowTitle();
  updateStatus();
  resize(1280, 800);
  AddPreferencesAction(this);
  // Last, so it finds every action; before restoreSettings() restores its place.
  BuildMainToolBar(this);
  restoreSettings();
}

MainWindow::~MainWindow() {
  // The undo stack emits cleanChanged() when it is destroyed with edits on it,
  // after this part of the window is gone.
  disconnect(document_->undoStack(), nullptr, this, nullptr);
  // It watches the undo stack too and removes the recovery files (a clean exit).
  delete project_actions_;
  project_actions_ = nullptr;
  // The adapters hold VTK actors of the scene view: remove them first.
  delete track_display_;
  delete rig_display_;
}

QUndoStack* MainWindow::undoStack() const { return document_->undoStack(); }

void MainWindow::createCentralWidgets() {
  stereo_views_ = new StereoViewPanel(document_, this);
  stereo_views_->setObjectName("StereoViews");
  scene_view_ = new SceneView(this);
  scene_view_->setObjectName("SceneView");
  track_display_ = new TrackDisplay(document_, scene_view_);
  rig_display_ = new RigDisplay(document_, scene_view_);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->setObjectName("CentralSplitter");
  splitter->addWidget(stereo_views_);
  splitter->addWidget(scene_view_);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 1);
  splitter->setChildrenCollapsible(false);
  // Small enough for a 1280x800 screen, big enough to rotate the swarm.
  scene_view_->setMinimumSize(240, 160);
  central_splitter_ = splitter;

  read_only_banner_ = new QLabel(this);
  read_only_banner_->setObjectName("ReadOnlyBanner");
  read_only_banner_->setWordWrap(true);
  read_only_banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  read_only_banner_->setStyleSheet(
      "QLabel { background: #fdecea; color: #7a1a10; border: 1px solid #e3a59d; padding: 6px; }");
  read_only_banner_->hide();
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(read_only_banner_);
  layout->addWidget(splitter, 1);
  setCentralWidget(central);
  central->installEventFilter(this);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched == centralWidget() && event->type() == QEvent::Resize) updateCentralOrientation();
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::updateCentralOrientation() {
  const QSize size = centralWidget()->size();
  const Qt::Orientation wanted = size.width() >= kSideBySideWidth ? Qt::Horizontal : Qt::Vertical;
  if (central_splitter_->orientation() == wanted) return;
  central_splitter_->setOrientation(wanted);
  // The image views get most of the room; after a switch the user's sizes
  // of the other orientation mean nothing.
  const int length = wanted == Qt::Horizontal ? size.width() : size.height();
  const int images = wanted == Qt::Horizontal ? length * 2 / 3 : length * 3 / 5;
  central_splitter_->setSizes({images, length - images});
}

void MainWindow::updateReadOnlyBanner() {
  const Error* mismatch = document_->rigMismatch();
  read_only_banner_->setVisible(mismatch != nullptr);
  if (!mismatch) return;
  read_only_banner_->setText(
      tr("Read-only, because the calibration does not fit the images (%1). Open a calibration "
         "that fits (File > Open Calibration) to edit, import or run.")
          .arg(ToQString(mismatch->what())));
}

void MainWindow::createDocks() {
  timeline_ = new TimelinePanel(document_, this);
  timeline_dock_ = new QDockWidget(tr("Timeline"), this);
  timeline_dock_->setObjectName("TimelineDock");
  timeline_dock_->setWidget(timeline_);
  addDockWidget(Qt::BottomDockWidgetArea, timeline_dock_);

  track_table_ = new TrackTablePanel(document_, this);
  table_dock_ = new QDockWidget(tr("Tracks"), this);
  table_dock_->setObjectName("TrackTableDock");
  table_dock_->setWidget(track_table_);
  addDockWidget(Qt::RightDockWidgetArea, table_dock_);
  statistics_dock_ = new QDockWidget(tr("Statistics"), this);
  statistics_dock_->setObjectName("StatisticsDock");
  statistics_ = new StatisticsPanel(document_, statistics_dock_);
  statistics_dock_->setWidget(statistics_);
  addDockWidget(Qt::RightDockWidgetArea, statistics_dock_);
  tabifyDockWidget(table_dock_, statistics_dock_);
  table_dock_->raise();
  resizeDocks({table_dock_}, {380}, Qt::Horizontal);
}

void MainWindow::createMenus() {
  QMenu* file_menu = menuBar()->addMenu(tr("&File"));
  file_menu->setObjectName("FileMenu");
  QAction* new_project =
      file_menu->addAction(tr("&New Project..."), this, &MainWindow::newProjectDialog);
  new_project->setShortcut(QKeySequence::New);
  new_project->setObjectName("NewProjectAction");
  file_menu->addSeparator();
  QAction* open_calibration = file_menu->addAction(tr("Open &Calibration..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Calibration"), {}, tr("Calibration (*.yml *.yaml *.xml *.json);;All (*)"));
    if (!path.isEmpty()) openCalibration(path);
  });
  file_menu->addAction(tr("Open &Tracks..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Tracks"), {},
                                                      tr("Tracks CSV (*.csv);;All (*)"));
    if (!path.isEmpty()) openTracks(path);
  });
  file_menu->addAction(tr("Open &Ground Truth..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Ground Truth"), {},
                                                      tr("Tracks CSV (*.csv);;All (*)"));
    if (!path.isEmpty()) openGroundTruth(path);
  });
  for (View view : {View::kLeft, View::kRight}) {
    const bool left = view == View::kLeft;
    const QString text = left ? tr("Open &Left Detections...") : tr("Open &Right Detections...");
    const QString title = left ? tr("Open Left Detections") : tr("Open Right Detections");
    file_menu->addAction(text, this, [this, view, title] {
      const QString path =
          QFileDialog::getOpenFileName(this, title, {}, tr("Detections CSV (*.csv);;All (*)"));
      if (!path.isEmpty()) openDetections(view, path);
    });
  }
  QAction* demo = file_menu->addAction(tr("Open &Demo"), this, &MainWindow::openDemo);
  demo->setObjectName("OpenDemoAction");
  demo->setToolTip(
      tr("A simulated swarm of 150 objects over 200 frames, with its calibration "
         "and ground truth; generated on first use"));
  file_menu->addAction(tr("Open Si&mulation Folder..."), this, [this] {
    if (!project_actions_->maybeSaveChanges()) return;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open Simulation Folder"));
    if (!dir.isEmpty()) openSimulationFolder(dir);
  });
  recent_menu_ = file_menu->addMenu(tr("O&pen Recent"));
  recent_menu_->setObjectName("RecentMenu");
  rebuildRecentMenu();
  file_menu->addSeparator();
  file_menu->addAction(tr("Save Trac&ks As..."), this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save Tracks"), {}, tr("Tracks CSV (*.csv)"));
    if (path.isEmpty()) return;
    tryLoad(tr("save the tracks"), path, [&] {
      WriteTracksCsv(LocalPath(path), document_->tracks());
      document_->undoStack()->setClean();
    });
  });
  file_menu->addSeparator();
  QAction* quit = file_menu->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  quit->setMenuRole(QAction::QuitRole);
  quit->setObjectName("QuitAction");
  project_actions_ = new ProjectActions(this, file_menu, open_calibration, quit);

  QMenu* edit_menu = menuBar()->addMenu(tr("&Edit"));
  edit_menu->setObjectName("EditMenu");
  QAction* select_none =
      edit_menu->addAction(tr("Select &None"), document_, &Document::clearSelection);
  select_none->setShortcut(QKeySequence(Qt::Key_Escape));

  QMenu* view_menu = menuBar()->addMenu(tr("&View"));
  view_menu->setObjectName("ViewMenu");
  createViewMenu(view_menu);

  QMenu* tools_menu = menuBar()->addMenu(tr("&Tools"));
  tools_menu->setObjectName("ToolsMenu");
  QAction* calibrate =
      tools_menu->addAction(tr("&Calibrate Cameras..."), this, [this] { showCalibrationWizard(); });
  calibrate->setObjectName("CalibrateAction");
  calibrate->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  calibrate->setToolTip(tr("Make a rig file from recordings of a chessboard or circle grid"));
  tools_menu->addSeparator();

  QMenu* help_menu = menuBar()->addMenu(tr("&Help"));
  help_menu->setObjectName("HelpMenu");
  QAction* about = help_menu->addAction(tr("&About SwarmTrack"), this, &MainWindow::showAbout);
  about->setMenuRole(QAction::AboutRole);
  help_menu->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createViewMenu(QMenu* view_menu) {
  // Image views.
  QMenu* images = view_menu->addMenu(tr("&Images"));
  images->setObjectName("ImagesMenu");
  QAction* fit =
      images->addAction(tr("&Fit to Window"), stereo_views_, &StereoViewPanel::fitToWindow);
  fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  QAction* one =
      images->addAction(tr("&Actual Size (1:1)"), stereo_views_, &StereoViewPanel::zoomOneToOne);
  one->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  QAction* sync = images->addAction(tr("&Synced Zoom"));
  sync->setObjectName("SyncZoomAction");
  sync->setCheckable(true);
  connect(sync, &QAction::toggled, stereo_views_, &StereoViewPanel::setSyncZoom);
  images->addSeparator();
  auto add_layer = [&](const QString& text, const char* name, ImageView::Layer layer, bool on) {
    QAction* action = images->addAction(text);
    action->setObjectName(name);
    action->setCheckable(true);
    action->setChecked(on);
    stereo_views_->setLayerVisible(layer, on);
    connect(action, &QAction::toggled, this,
            [this, layer](bool visible) { stereo_views_->setLayerVisible(layer, visible); });
  };
  add_layer(tr("&Detections"), "ShowDetectionsAction", ImageView::Layer::kDetections, true);
  add_layer(tr("Track &Markers"), "ShowMarkersAction", ImageView::Layer::kMarkers, true);
  add_layer(tr("&Trails"), "ShowTrailsAction", ImageView::Layer::kTrails, true);
  add_layer(tr("&Epipolar Curve on Hover"), "ShowEpipolarAction", ImageView::Layer::kEpipolar,
            true);
  QAction* labels = images->addAction(tr("Track &Ids"));
  labels->setCheckable(true);
  labels->setChecked(true);
  connect(labels, &QAction::toggled, stereo_views_, &StereoViewPanel::setShowLabels);
  QMenu* trail_menu = images->addMenu(tr("Trail &Length"));
  auto* trail_group = new QActionGroup(this);
  for (int frames : {5, 10, 25, 50, 100}) {
    QAction* action = trail_menu->addAction(tr("%n frame(s)", nullptr, frames));
    action->setCheckable(true);
    action->setChecked(frames == 10);
    trail_group->addAction(action);
    connect(action, &QAction::triggered, this,
            [this, frames] { stereo_views_->setTrailLength(frames); });
  }

  // 3D view.
  QMenu* scene = view_menu->addMenu(tr("&3D View"));
  scene->setObjectName("SceneMenu");
  QAction* reset = scene->addAction(tr("&Reset Camera"), scene_view_, &SceneView::resetCamera);
  reset->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));  // Ctrl+R: Reconstruct
  scene->addAction(tr("&Front"), scene_view_, &SceneView::viewFront);
  scene->addAction(tr("&Top"), scene_view_, &SceneView::viewTop);
  QAction* from_left = scene->addAction(tr("From &Left Camera"), this,
                                        [this] { rig_display_->viewFromCamera(View::kLeft); });
  QAction* from_right = scene->addAction(tr("From R&ight Camera"), this,
                                         [this] { rig_display_->viewFromCamera(View::kRight); });
  auto update_camera_actions = [this, from_left, from_right] {
    from_left->setEnabled(rig_display_->hasCameras());
    from_right->setEnabled(rig_display_->hasCameras());
  };
  connect(document_, &Document::rigChanged, this, update_camera_actions);
  update_camera_actions();
  scene->addSeparator();
  QAction* by_speed = scene->addAction(tr("Colour by &Speed"));
  by_speed->setObjectName("ColorBySpeedAction");
  by_speed->setCheckable(true);
  connect(by_speed, &QAction::toggled, this, [this](bool on) {
    track_display_->setColorMode(on ? TrackDisplay::ColorMode::kBySpeed
                                    : TrackDisplay::ColorMode::kById);
  });
  // On by default; a user who turns it off keeps it off in the next session.
  QAction* dim = scene->addAction(tr("&Dim Unselected Tracks"));
  dim->setObjectName("DimUnselectedAction");
  dim->setCheckable(true);
  dim->setToolTip(
      tr("While tracks are selected, draw the other tracks faint, so the selection stands out"));
  dim->setChecked(QSettings().value(kDimUnselectedKey, true).toBool());
  track_display_->setDimUnselected(dim->isChecked());
  connect(dim, &QAction::toggled, this, [this](bool on) {
    track_display_->setDimUnselected(on);
    QSettings().setValue(kDimUnselectedKey, on);
  });
  QMenu* window_menu = scene->addMenu(tr("Time &Window"));
  auto* window_group = new QActionGroup(this);
  for (int half_width : {0, 5, 10, 25, 50}) {
    QAction* action = window_menu->addAction(
        half_width == 0 ? tr("Whole Tracks") : tr("\u00b1%n Frames", nullptr, half_width));
    action->setCheckable(true);
    action->setChecked(half_width == 0);
    window_group->addAction(action);
    connect(action, &QAction::triggered, this,
            [this, half_width] { track_display_->setTimeWindow(half_width); });
  }

  // Frames.
  QMenu* frames = view_menu->addMenu(tr("F&rame"));
  frames->setObjectName("FrameMenu");
  frames->addAction(timeline_->playAction());
  frames->addSeparator();
  frames->addActions(timeline_->navigationActions());

  view_menu->addSeparator();
  view_menu->addAction(timeline_dock_->toggleViewAction());
  view_menu->addAction(table_dock_->toggleViewAction());
  view_menu->addAction(statistics_dock_->toggleViewAction());
  QAction* full_screen = view_menu->addAction(tr("&Full Screen"));
  full_screen->setCheckable(true);
  full_screen->setShortcut(QKeySequence::FullScreen);
  connect(full_screen, &QAction::toggled, this,
          [this](bool on) { on ? showFullScreen() : showNormal(); });
}

void MainWindow::updateVolume() {
  // The volume is the tracks' bounding box, padded; unit cube without tracks.
  std::array<double, 6> bounds = track_display_->trackBounds();
  if (bounds[0] > bounds[1]) bounds = {0, 1, 0, 1, 0, 1};
  double size = 0;
  for (int axis = 0; axis < 3; ++axis)
    size = std::max(size, bounds[2 * axis + 1] - bounds[2 * axis]);
  const double pad = 0.03 * std::max(size, 1e-6);
  for (int axis = 0; axis < 3; ++axis) {
    bounds[2 * axis] -= pad;
    bounds[2 * axis + 1] += pad;
  }
  if (bounds == scene_view_->volume()) return;
  scene_view_->setVolume(bounds[0], bounds[2], bounds[4], bounds[1], bounds[3], bounds[5]);
}

void MainWindow::updateStatus() {
  const int selected = document_->selection().size();
  QString text =
      tr("Frame %1 of %2  |  %n track(s)", nullptr, static_cast<int>(document_->tracks().size()))
          .arg(document_->currentFrame())
          .arg(document_->frameCount() - 1);
  if (selected > 0) text += tr("  |  %n selected", nullptr, selected);
  statusBar()->showMessage(text);
}

void MainWindow::updateWindowTitle() {
  const QString name = project_name_.isEmpty() ? tr("Untitled") : project_name_;
  setWindowTitle(tr("%1[*] - SwarmTrack").arg(name));
  setWindowModified(project_actions_ ? project_actions_->isModified()
                                     : !document_->undoStack()->isClean());
}

void MainWindow::setProjectName(const QString& name) {
  project_name_ = name;
  truth_folder_.clear();
  updateWindowTitle();
}

void MainWindow::showError(const QString& title, const QString& message) {
  // Window-modal and non-blocking, so tests and scripts can inspect it.
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
  box->setObjectName("ErrorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
}

bool MainWindow::tryLoad(const QString& what, const QString& path,
                         const std::function<void()>& load) {
  QString problem;
  try {
    load();
    return true;
  } catch (const Error& error) {
    problem = ErrorText(error, path);
  } catch (const std::exception& error) {
    problem = tr("%1: %2").arg(path, ToQString(error.what()));
  }
  showLoadError(what, path, problem);
  return false;
}

void MainWindow::showLoadError(const QString& what, const QString& path, const QString& problem) {
  statusBar()->showMessage(tr("Could not %1.").arg(what), 5000);
  showError(tr("Could not %1").arg(what), tr("Could not %1 from\n%2\n\n%3\n\nNothing was changed.")
                                              .arg(what, QFileInfo(path).fileName(), problem));
}

CalibrationWizard* MainWindow::showCalibrationWizard() {
  auto* wizard = new CalibrationWizard(this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->setProject(document_, projectFolder());
  connect(wizard, &CalibrationWizard::rigSaved, this,
          [this](const QString& path, bool use_in_project) {
            statusBar()->showMessage(tr("Saved the rig to %1.").arg(path), 5000);
            if (use_in_project) openCalibration(path);
          });
  wizard->show();
  return wizard;
}

QString MainWindow::projectFolder() const {
  if (!project_actions_->projectPath().isEmpty()) {
    return QFileInfo(project_actions_->projectPath()).absolutePath();
  }
  // Beside the images (a video's folder, or the folder that holds the image folder).
  for (View view : {View::kLeft, View::kRight}) {
    if (FrameSource* source = document_->frameSource(view)) {
      if (dynamic_cast<MemoryFrameSource*>(source)) continue;
      return QFileInfo(QDir::cleanPath(ToQString(source->path()))).absolutePath();
    }
  }
  return {};
}

bool MainWindow::openCalibration(const QString& path, RigTracks tracks) {
  std::optional<StereoRig> rig = readFile<StereoRig>(
      tr("open the calibration"), path, [file = LocalPath(path)] { return ReadRig(file); });
  if (!rig) return false;
  const bool ok = applyRig(std::move(*rig), path, tracks);
  if (ok) addRecentFile("calibration", path);
  return ok;
}

void MainWindow::showRigMismatch(const QString& rig_path, const Error& mismatch) {
  statusBar()->showMessage(tr("The calibration does not fit the images; nothing was changed."),
                           5000);
  showError(tr("The calibration does not fit the images"),
            tr("%1 does not fit the images of the project:\n\n%2\n\nNothing was changed.")
                .arg(QFileInfo(rig_path).fileName(), ToQString(mismatch.what())));
}

bool MainWindow::applyRig(StereoRig rig, const QString& path, RigTracks tracks) {
  if (const std::optional<Error> mismatch = document_->rigMismatchFor(rig, path)) {
    showRigMismatch(path, *mismatch);
    return false;
  }
  // A run reconstructs with the rig it started with: its tracks would not fit the new one.
  if (run_actions_->isRunning()) {
    showError(tr("A run is going"),
              tr("The calibration cannot change while a run goes. Cancel it first."));
    return false;
  }
  const int count = static_cast<int>(document_->tracks().size());
  if (count > 0 && tracks == RigTracks::kAsk) {
    QMessageBox box(
        QMessageBox::Question, tr("Tracks of the Previous Calibration"),
        tr("The project has %n track(s), made with the previous calibration.", nullptr, count),
        QMessageBox::NoButton, this);
    box.setObjectName("RigTracksDialog");
    box.setInformativeText(
        tr("Keep them and re-triangulate their 3D positions from their image positions with "
           "the new calibration, or clear them? Either way, Undo brings back the previous "
           "calibration and tracks."));
    QPushButton* keep = box.addButton(tr("&Keep and Re-triangulate"), QMessageBox::AcceptRole);
    keep->setObjectName("RetriangulateButton");
    QPushButton* clear = box.addButton(tr("C&lear the Tracks"), QMessageBox::DestructiveRole);
    clear->setObjectName("ClearTracksButton");
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(keep);
    box.exec();
    if (box.clickedButton() == keep) {
      tracks = RigTracks::kRetriangulate;
    } else if (box.clickedButton() == clear) {
      tracks = RigTracks::kClear;
    } else {
      statusBar()->showMessage(tr("The calibration was not changed."), 5000);
      return false;
    }
  }
  std::optional<TrackSet> new_tracks;
  QString message = tr("Calibration %1 in use.").arg(QFileInfo(path).fileName());
  if (count > 0 && tracks == RigTracks::kRetriangulate) {
    Retriangulation moved = RetriangulateTracks(document_->tracks(), rig);
    message +=
        ' ' + tr("%n point(s) re-triangulated", nullptr, static_cast<int>(moved.triangulated));
    if (moved.failed > 0) {
      message += tr(", %n without a 3D position now", nullptr, static_cast<int>(moved.failed));
    }
    if (moved.kept > 0) {
      message += tr(", %n without image positions kept as they were", nullptr,
                    static_cast<int>(moved.kept));
    }
    message += '.';
    new_tracks = std::move(moved.tracks);
  } else if (count > 0) {
    new_tracks = TrackSet();
    message += ' ' + tr("%n track(s) cleared.", nullptr, count);
  }
  document_->undoStack()->push(
      new SetRigCommand(document_, std::move(rig), path, std::move(new_tracks),
                        tr("Use Calibration %1").arg(QFileInfo(path).fileName())));
  statusBar()->showMessage(message, 8000);
  return true;
}

bool MainWindow::openTracks(const QString& path) {
  if (document_->isReadOnly()) {
    showError(tr("Could not open the tracks"), document_->readOnlyText());
    return false;
  }
  std::optional<TrackSet> tracks = readFile<TrackSet>(
      tr("open the tracks"), path, [file = LocalPath(path)] { return ReadTracksCsv(file); });
  const bool ok = tracks && tryLoad(tr("open the tracks"), path,
                                    [&] { document_->loadTracks(std::move(*tracks)); });
  if (ok) {
    addRecentFile("tracks", path);
    project_name_ = QFileInfo(path).fileName();
    truth_folder_.clear();
    updateWindowTitle();
  }
  return ok;
}

bool MainWindow::openGroundTruth(const QString& path) {
  std::optional<TrackSet> truth = readFile<TrackSet>(
      tr("open the ground truth"), path, [file = LocalPath(path)] { return ReadTracksCsv(file); });
  const bool ok = truth && tryLoad(tr("open the ground truth"), path,
                                   [&] { document_->loadGroundTruth(std::move(*truth), path); });
  if (ok) addRecentFile("truth", path);
  return ok;
}

bool MainWindow::openDetections(View view, const QString& path) {
  if (document_->isReadOnly()) {
    showError(tr("Could not open the detections"), document_->readOnlyText());
    return false;
  }
  std::optional<DetectionSequence> detections =
      readFile<DetectionSequence>(tr("open the detections"), path,
                                  [file = LocalPath(path)] { return ReadDetectionsCsv(file); });
  const bool ok = detections && tryLoad(tr("open the detections"), path, [&] {
                    document_->loadDetections(view, std::move(*detections), path);
                  });
  if (ok) addRecentFile(view == View::kLeft ? "left-detections" : "right-detections", path);
  return ok;
}

bool MainWindow::openProject(const QString& left_source, const QString& right_source,
                             const QString& calibration) {
  // A project over the three files, opened as any project is (read in the
  // background, all or nothing); only a rig that does not fit the images is
  // refused instead of opened read-only.
  QStringList missing;
  if (left_source.trimmed().isEmpty()) missing << tr("the left video or image folder");
  if (right_source.trimmed().isEmpty()) missing << tr("the right video or image folder");
  if (calibration.trimmed().isEmpty()) missing << tr("the calibration");
  if (!missing.isEmpty()) {
    showError(tr("Could not create the project"),
              tr("A new project needs %1.\n\nNothing was changed.").arg(missing.join(tr(", "))));
    return false;
  }
  const auto absolute = [](const QString& path) {
    return LocalPath(QFileInfo(path).absoluteFilePath());
  };
  Project project;
  project.left.path = absolute(left_source);
  project.right.path = absolute(right_source);
  project.rig = absolute(calibration);
  return project_actions_->applyProject(project, left_source, {}, QFileInfo(left_source).fileName(),
                                        ProjectActions::OnRigMismatch::kRefuse);
}

bool MainWindow::openSimulationFolder(const QString& dir) {
  // A project over the folder's files (core/project), opened as any project
  // is: read in the background, the rig checked against the frames.
  const QDir folder(dir);
  const Project project = ProjectFromSimulationFolder(LocalPath(dir));
  if (!project_actions_->applyProject(
          project, dir, {}, tr("%1 (ground truth shown as tracks)").arg(folder.dirName()))) {
    return false;
  }
  truth_folder_ = folder.dirName();
  addRecentFile("simulation", dir);
  return true;
}

QString MainWindow::demoDirectory() {
  // The command line's folder (`swarmtrack demo`, ./run), so the demo is
  // generated once and projects saved from it point to one place.
  return QFile::decodeName(DefaultDemoDirectory().c_str());
}

void MainWindow::openDemo() {
  if (demo_task_ && demo_task_->isRunning()) return;
  if (!project_actions_->maybeSaveChanges()) return;
  if (!demo_task_) {
    demo_task_ = new BackgroundTask(this);
    connect(demo_task_, &BackgroundTask::finished, this, &MainWindow::demoFinished);
  }
  const QString dir = demoDirectory();
  auto* dialog = new QProgressDialog(tr("Preparing the demo..."), tr("Cancel"), 0, 0, this);
  dialog->setObjectName("DemoProgress");
  dialog->setWindowTitle(tr("Open Demo"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setMinimumDuration(300);
  dialog->setWindowModality(Qt::WindowModal);
  demo_dialog_ = dialog;
  connect(dialog, &QProgressDialog::canceled, demo_task_, &BackgroundTask::cancel);
  connect(demo_task_, &BackgroundTask::progress, dialog,
          [dialog](const QString& stage, qint64 done, qint64 total, const QString&, double,
                   double seconds_left) {
            dialog->setMaximum(static_cast<int>(total));
            dialog->setValue(static_cast<int>(done));
            QString text =
                tr("Generating the demo: %1 %2 of %3").arg(StageText(stage)).arg(done).arg(total);
            if (seconds_left >= 0) text += tr(" (%1 s left)").arg(qRound(seconds_left));
            dialog->setLabelText(text);
          });
  statusBar()->showMessage(tr("Preparing the demo in %1...").arg(dir));
  demo_task_->start(
      [path = LocalPath(dir)](const ProgressCallback& progress, const StopToken& stop) {
        DemoDataset dataset;
        return EnsureDemoDataset(path, DemoDatasetOptions(), &dataset, progress, stop);
      });
}

void MainWindow::demoFinished(RunStatus status, const QString& error) {
  if (demo_dialog_) demo_dialog_->close();
  bool ok = false;
  if (status == RunStatus::kSuccess) {
    ok = openSimulationFolder(demoDirectory());
  } else if (status == RunStatus::kFailed) {
    showError(tr("Could not generate the demo"),
              tr("Could not generate the demo in\n%1\n\n%2").arg(demoDirectory(), error));
  } else {
    statusBar()->showMessage(tr("Demo generation cancelled."), 5000);
  }
  emit demoOpened(ok);
}

void MainWindow::newProjectDialog() {
  if (!project_actions_->maybeSaveChanges()) return;
  QDialog dialog(this);
  dialog.setObjectName("NewProjectDialog");
  dialog.setWindowTitle(tr("New Project"));
  auto* form = new QFormLayout(&dialog);
  auto add_row = [&](const QString& label, bool folder_or_file, const QString& filter,
                     const char* name) {
    auto* edit = new QLineEdit(&dialog);
    edit->setObjectName(name);
    edit->setMinimumWidth(380);
    auto* browse = new QPushButton(tr("Browse..."), &dialog);
    auto* row = new QHBoxLayout;
    row->addWidget(edit, 1);
    row->addWidget(browse);
    form->addRow(label, row);
    connect(browse, &QPushButton::clicked, &dialog, [&dialog, edit, folder_or_file, filter] {
      QString path;
      if (folder_or_file) {
        // A video file or, when cancelled, a folder of images.
        path = QFileDialog::getOpenFileName(&dialog, tr("Video"), edit->text(), filter);
        if (path.isEmpty()) {
          path =
              QFileDialog::getExistingDirectory(&dialog, tr("Image Sequence Folder"), edit->text());
        }
      } else {
        path = QFileDialog::getOpenFileName(&dialog, tr("Calibration"), edit->text(), filter);
      }
      if (!path.isEmpty()) edit->setText(path);
    });
    return edit;
  };
  const QString videos = tr("Videos (*.avi *.mp4 *.mkv *.mov)");
  QLineEdit* left = add_row(tr("Left video or image folder:"), true, videos, "NewProjectLeft");
  QLineEdit* right = add_row(tr("Right video or image folder:"), true, videos, "NewProjectRight");
  QLineEdit* calibration =
      add_row(tr("Calibration:"), false, tr("Calibration (*.yml *.yaml *.xml *.json);;All (*)"),
              "NewProjectCalibration");
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  openProject(left->text(), right->text(), calibration->text());
}

void MainWindow::addRecentFile(const QString& kind, const QString& path) {
  QSettings settings;
  QStringList entries = settings.value(kRecentKey).toStringList();
  const QString entry = kind + '|' + QFileInfo(path).absoluteFilePath();
  entries.removeAll(entry);
  entries.prepend(entry);
  while (entries.size() > kMaxRecentFiles) entries.removeLast();
  settings.setValue(kRecentKey, entries);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList entries = QSettings().value(kRecentKey).toStringList();
  const QMap<QString, QString> kind_names = {{"project", tr("project")},
                                             {"calibration", tr("calibration")},
                                             {"simulation", tr("simulation")},
                                             {"tracks", tr("tracks")},
                                             {"truth", tr("ground truth")},
                                             {"left-detections", tr("left detections")},
                                             {"right-detections", tr("right detections")}};
  for (const QString& entry : entries) {
    const QString kind = entry.section('|', 0, 0);
    const QString path = entry.section('|', 1);
    QAction* action = recent_menu_->addAction(
        tr("%1 (%2)").arg(QFileInfo(path).fileName(), kind_names.value(kind, kind)));
    action->setToolTip(path);
    connect(action, &QAction::triggered, this, [this, kind, path] {
      if (kind == "project") {
        if (project_actions_->maybeSaveChanges()) project_actions_->openProjectFile(path);
      } else if (kind == "calibration") {
        openCalibration(path);
      } else if (kind == "simulation") {
        if (project_actions_->maybeSaveChanges()) openSimulationFolder(path);
      } else if (kind == "tracks") {
        openTracks(path);
      } else if (kind == "truth") {
        openGroundTruth(path);
      } else if (kind == "left-detections") {
        openDetections(View::kLeft, path);
      } else if (kind == "right-detections") {
        openDetections(View::kRight, path);
      }
    });
  }
  recent_menu_->setEnabled(!entries.isEmpty());
}

QString MainWindow::versionReport() {
  return tr("SwarmTrack %1\nQt %2 (built with %3)\nVTK %4\nOpenCV %5")
      .arg(QString::fromLatin1(kSwarmTrackVersion), QString::fromLatin1(qVersion()),
           QString::fromLatin1(QT_VERSION_STR), QString::fromLatin1(vtkVersion::GetVTKVersion()),
           QString::fromLatin1(CV_VERSION));
}

void MainWindow::showAbout() {
  QMessageBox box(this);
  box.setObjectName("AboutDialog");
  box.setWindowTitle(tr("About SwarmTrack"));
  box.setIconPixmap(windowIcon().pixmap(64, 64));
  box.setText(
      tr("<h3>SwarmTrack</h3><p>3D trajectories of swarms from two synchronized, "
         "calibrated cameras, by joint stereo matching and tracking.</p>"));
  box.setInformativeText(versionReport().replace('\n', "<br>"));
  box.exec();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (project_actions_ && !project_actions_->maybeSaveChanges()) {
    event->ignore();
    return;
  }
  saveSettings();
  event->accept();
}

void MainWindow::restoreSettings() {
  QSettings settings;
  const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings.value(kStateKey).toByteArray();
  if (!state.isEmpty()) restoreState(state);
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState());
}

}  // namespace swarmtrack
