#include "app/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include <opencv2/core/version.hpp>
#include <vtkVersion.h>

#include "app/version.h"
#include "widgets/scene_view.h"

namespace swarmtrack {
namespace {
constexpr const char* kGeometryKey = "mainWindow/geometry";
constexpr const char* kStateKey = "mainWindow/state";
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setWindowTitle(tr("SwarmTrack"));
  undo_stack_ = new QUndoStack(this);

  scene_view_ = new SceneView(this);
  scene_view_->setObjectName("SceneView");
  setCentralWidget(scene_view_);

  createMenus();
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
  restoreSettings();
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus() {
  QMenu* file_menu = menuBar()->addMenu(tr("&File"));
  file_menu->setObjectName("FileMenu");
  QAction* quit = file_menu->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  quit->setMenuRole(QAction::QuitRole);

  QMenu* edit_menu = menuBar()->addMenu(tr("&Edit"));
  edit_menu->setObjectName("EditMenu");
  QAction* undo = undo_stack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_stack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit_menu->addAction(undo);
  edit_menu->addAction(redo);

  QMenu* view_menu = menuBar()->addMenu(tr("&View"));
  view_menu->setObjectName("ViewMenu");
  QAction* reset_camera =
      view_menu->addAction(tr("&Reset Camera"), scene_view_, &SceneView::resetCamera);
  reset_camera->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  QAction* full_screen = view_menu->addAction(tr("&Full Screen"));
  full_screen->setCheckable(true);
  full_screen->setShortcut(QKeySequence::FullScreen);
  connect(full_screen, &QAction::toggled, this,
          [this](bool on) { on ? showFullScreen() : showNormal(); });

  QMenu* tools_menu = menuBar()->addMenu(tr("&Tools"));
  tools_menu->setObjectName("ToolsMenu");

  QMenu* help_menu = menuBar()->addMenu(tr("&Help"));
  help_menu->setObjectName("HelpMenu");
  QAction* about = help_menu->addAction(tr("&About SwarmTrack"), this, &MainWindow::showAbout);
  about->setMenuRole(QAction::AboutRole);
  help_menu->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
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
  box.setText(tr("<h3>SwarmTrack</h3><p>3D trajectories of swarms from two synchronized, "
                 "calibrated cameras, by joint stereo matching and tracking.</p>"));
  box.setInformativeText(versionReport().replace('\n', "<br>"));
  box.exec();
}

void MainWindow::closeEvent(QCloseEvent* event) {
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
