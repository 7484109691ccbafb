#include "app/project_actions.h"

#include "app/export_dialog.h"
#include "app/main_window.h"
#include "app/version.h"
#include "core/base/error.h"
#include "core/project/options_json.h"
#include "core/tracks/tracks_csv.h"
#include "widgets/document/document.h"
#include "widgets/document/error_text.h"
#include "widgets/document/local_path.h"
#include "widgets/scene/scene_view.h"

#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QLockFile>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <fstream>

namespace swarmtrack {
namespace {

constexpr int kDefaultAutosaveMs = 60 * 1000;
constexpr const char* kRecoveryProject = "recovery.swarmproj";
constexpr const char* kLockName = "session.lock";

QString FromPath(const std::string& path) { return QFile::decodeName(path.c_str()); }

// The translated problem, its location and the core's detail (ErrorText).
QString ErrorMessage(const std::exception& error) { return ErrorText(error); }

}  // namespace

ProjectActions::ProjectActions(MainWindow* window, QMenu* file_menu, QAction* insert_before,
                               QAction* export_before)
    : QObject(window), window_(window), document_(window->document()) {
  setObjectName("ProjectActions");
  createActions(file_menu, insert_before, export_before);

  QUndoStack* undo = document_->undoStack();
  connect(undo, &QUndoStack::indexChanged, this, &ProjectActions::markChanged);
  connect(undo, &QUndoStack::cleanChanged, this, &ProjectActions::markChanged);
  connect(document_, &Document::parametersChanged, this, [this] {
    if (loading_) return;
    changed_outside_undo_ = true;
    markChanged();
  });

  autosave_timer_ = new QTimer(this);
  autosave_timer_->setObjectName("AutosaveTimer");
  autosave_timer_->setInterval(kDefaultAutosaveMs);
  connect(autosave_timer_, &QTimer::timeout, this, &ProjectActions::autosave);
  autosave_timer_->start();
}

// A clean exit: the recovery files are not needed any more.
ProjectActions::~ProjectActions() { removeRecoveryFiles(); }

void ProjectActions::createActions(QMenu* file_menu, QAction* insert_before,
                                   QAction* export_before) {
  open_action_ = new QAction(QIcon(":/icons/open.svg"), tr("&Open Project..."), this);
  open_action_->setObjectName("OpenProjectAction");
  open_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_O));
  open_action_->setToolTip(tr("Open a SwarmTrack project (.swarmproj)"));
  connect(open_action_, &QAction::triggered, this, &ProjectActions::openDialog);

  close_action_ = new QAction(tr("Close Pro&ject"), this);
  close_action_->setObjectName("CloseProjectAction");
  close_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_W));
  close_action_->setToolTip(tr("Close the project and start from an empty one"));
  connect(close_action_, &QAction::triggered, this, [this] { closeProject(); });

  save_action_ = new QAction(QIcon(":/icons/save.svg"), tr("&Save Project"), this);
  save_action_->setObjectName("SaveProjectAction");
  save_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
  save_action_->setToolTip(tr("Save the project and its tracks"));
  connect(save_action_, &QAction::triggered, this, [this] { save(); });

  save_as_action_ = new QAction(tr("Save Project &As..."), this);
  save_as_action_->setObjectName("SaveProjectAsAction");
  save_as_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(save_as_action_, &QAction::triggered, this, [this] {
    QString path = QFileDialog::getSaveFileName(window_, tr("Save Project As"), project_path_,
                                                tr("SwarmTrack projects (*.swarmproj)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += ".swarmproj";
    saveAs(path);
  });

  export_action_ = new QAction(QIcon(":/icons/export.svg"), tr("&Export..."), this);
  export_action_->setObjectName("ExportAction");
  export_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  export_action_->setToolTip(
      tr("Export tracks as tracks CSV, DLTdv8 xypts/xyzpts CSV or JSON with metadata"));
  connect(export_action_, &QAction::triggered, this, &ProjectActions::exportDialog);

  import_action_ = new QAction(tr("&Import Tracks..."), this);
  import_action_->setObjectName("ImportTracksAction");
  import_action_->setToolTip(
      tr("Replace the tracks with a tracks CSV or DLTdv8 xyzpts/xypts file (undoable)"));
  connect(import_action_, &QAction::triggered, this, &ProjectActions::importDialog);

  file_menu->insertAction(insert_before, open_action_);
  file_menu->insertAction(insert_before, save_action_);
  file_menu->insertAction(insert_before, save_as_action_);
  file_menu->insertAction(insert_before, close_action_);
  file_menu->insertSeparator(insert_before);
  file_menu->insertAction(export_before, export_action_);
  file_menu->insertAction(export_before, import_action_);
  file_menu->insertSeparator(export_before);
}

bool ProjectActions::isModified() const {
  return changed_outside_undo_ || !document_->undoStack()->isClean();
}

void ProjectActions::markChanged() {
  if (loading_) return;
  ++change_count_;
  // Back at the saved state (undo): an older autosave must not be offered.
  if (!isModified()) removeRecoveryFiles();
  window_->updateWindowTitle();
}

void ProjectActions::showError(const QString& title, const QString& message) {
  // Window-modal and non-blocking, like MainWindow's, so tests can read it.
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, window_);
  box->setObjectName("ErrorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
  window_->statusBar()->showMessage(title, 5000);
}

// --- open -------------------------------------------------------------------

void ProjectActions::reportUnread(const QString& path, const QString& problem, const QString& title,
                                  const QString& failure) {
  const QString name = QFileInfo(path).fileName();
  if (problem.isEmpty()) {  // cancelled
    window_->statusBar()->showMessage(tr("Stopped opening %1; nothing was changed.").arg(name),
                                      5000);
  } else {
    showError(title, failure.arg(name, problem));
  }
}

void ProjectActions::openDialog() {
  if (!maybeSaveChanges()) return;
  const QString path =
      QFileDialog::getOpenFileName(window_, tr("Open Project"), QFileInfo(project_path_).path(),
                                   tr("SwarmTrack projects (*.swarmproj);;All files (*)"));
  if (!path.isEmpty()) openProjectFile(path);
}

bool ProjectActions::openProjectFile(const QString& path) {
  // Read off the GUI thread: a project on a stalled share never freezes the window.
  QString problem;
  const std::optional<Project> read = window_->fileReads()->read<Project>(
      QFileInfo(path).fileName(), [file = LocalPath(path)] { return ReadProject(file); }, &problem);
  if (!read) {
    reportUnread(path, problem, tr("Could not open the project"),
                 tr("Could not open the project %1:\n\n%2\n\nNothing was changed."));
    return false;
  }
  const Project& project = *read;
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (!applyProject(project, path, absolute, QFileInfo(path).fileName())) return false;
  window_->addRecentFile("project", project_path_);
  if (!document_->isReadOnly()) {
    window_->statusBar()->showMessage(tr("Opened %1.").arg(project_path_), 5000);
  }
  return true;
}

bool ProjectActions::applyProject(const Project& project, const QString& file, const QString& path,
                                  const QString& name, OnRigMismatch on_mismatch) {
  // Everything is read before anything is replaced, off the GUI thread.
  QString problem;
  std::optional<ProjectData> loaded = window_->fileReads()->read<ProjectData>(
      QFileInfo(file).fileName(), [project] { return LoadProjectData(project); }, &problem);
  if (!loaded) {
    reportUnread(file, problem, tr("Could not open the project"),
                 tr("Could not open the project %1: a file it refers to is not usable.\n\n%2\n\n"
                    "Nothing was changed."));
    return false;
  }
  ProjectData& data = *loaded;
  if (data.rig_mismatch && on_mismatch == OnRigMismatch::kRefuse) {
    window_->showRigMismatch(FromPath(project.rig), *data.rig_mismatch);
    return false;
  }
  DocumentContents contents;
  contents.rig = std::move(data.rig);
  if (contents.rig) contents.rig_path = FromPath(project.rig);
  contents.left = std::move(data.left);
  contents.right = std::move(data.right);
  contents.detections = {data.left_detections.value_or(DetectionSequence()),
                         data.right_detections.value_or(DetectionSequence())};
  contents.detections_paths = {FromPath(project.left_detections),
                               FromPath(project.right_detections)};
  contents.ground_truth = data.ground_truth.value_or(TrackSet());
  contents.ground_truth_path = FromPath(project.ground_truth);
  contents.tracks = data.tracks.value_or(TrackSet());
  contents.detection = project.detection;
  contents.reconstruction = project.reconstruction;
  contents.current_frame = project.current_frame;
  contents.selection = QSet<TrackId>(project.selection.begin(), project.selection.end());
  replaceProject(std::move(contents), path, name, project);
  return true;
}

void ProjectActions::replaceProject(DocumentContents contents, const QString& path,
                                    const QString& name, const Project& opened) {
  {
    QScopedValueRollback<bool> guard(loading_, true);
    document_->replaceContents(std::move(contents));
  }
  // The previous project's unsaved work was saved or discarded before this.
  removeRecoveryFiles();
  project_path_ = path;
  opened_ = opened;
  changed_outside_undo_ = false;
  ++change_count_;
  window_->setProjectName(name);  // also updates the title
  emit projectFileChanged(project_path_);
  if (const Error* mismatch = document_->rigMismatch()) {
    showError(tr("The rig does not fit the images"),
              tr("%1 opens read-only: its calibration does not fit its images.\n\n%2\n\n"
                 "Edits, imports and runs are refused until a calibration that fits replaces "
                 "it (File > Open Calibration).")
                  .arg(name.isEmpty() ? tr("The project") : name,
                       QString::fromStdString(mismatch->what())));
  }
}

bool ProjectActions::closeProject() {
  if (!maybeSaveChanges()) return false;
  replaceProject(DocumentContents(), {}, {});
  window_->statusBar()->showMessage(tr("Closed the project."), 5000);
  return true;
}

// --- save -------------------------------------------------------------------

bool ProjectActions::save() {
  if (project_path_.isEmpty()) {
    QString path = QFileDialog::getSaveFileName(window_, tr("Save Project"), {},
                                                tr("SwarmTrack projects (*.swarmproj)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += ".swarmproj";
    return saveAs(path);
  }
  return saveAs(project_path_);
}

bool ProjectActions::saveAs(const QString& path) {
  QString error;
  if (!writeProject(path, false, &error)) {
    showError(tr("Could not save the project"),
              tr("Could not save the project %1:\n\n%2\n\nThe files on disk were not replaced.")
                  .arg(path, error));
    return false;
  }
  project_path_ = QFileInfo(path).absoluteFilePath();
  changed_outside_undo_ = false;
  document_->undoStack()->setClean();
  removeRecoveryFiles();
  window_->addRecentFile("project", project_path_);
  window_->setProjectName(QFileInfo(path).fileName());
  window_->statusBar()->showMessage(tr("Saved %1.").arg(project_path_), 5000);
  emit projectFileChanged(project_path_);
  return true;
}

bool ProjectActions::writeProject(const QString& path, bool recovery, QString* error) {
  // What the document holds, with the files it came from; SaveProjectData
  // refers to those that exist and writes the rest beside the project.
  Project project;
  project.software_version = kSwarmTrackVersion;
  for (View view : {View::kLeft, View::kRight}) {
    FrameSource* source = document_->frameSource(view);
    // In-memory frames (tests, generated data) have no file to refer to.
    if (!source || dynamic_cast<MemoryFrameSource*>(source)) continue;
    ProjectSource& saved = view == View::kLeft ? project.left : project.right;
    const ProjectSource& opened = view == View::kLeft ? opened_.left : opened_.right;
    saved.path = source->path();
    saved.frame_offset = opened.path == saved.path ? opened.frame_offset : 0;
  }
  const auto known_path = [](const QString& path) {
    return path.isEmpty() ? std::string() : LocalPath(QFileInfo(path).absoluteFilePath());
  };
  project.rig = known_path(document_->rigPath());
  project.left_detections = known_path(document_->detectionsPath(View::kLeft));
  project.right_detections = known_path(document_->detectionsPath(View::kRight));
  project.ground_truth = known_path(document_->groundTruthPath());
  project.detection = document_->detectionOptions();
  project.reconstruction = document_->reconstructionOptions();
  project.current_frame = document_->currentFrame();
  project.selection.assign(document_->selection().begin(), document_->selection().end());
  std::sort(project.selection.begin(), project.selection.end());
  if (recovery) project.recovery_of = LocalPath(project_path_);

  ProjectDataToSave data;
  data.rig = document_->rig();
  data.left_detections = &document_->detections(View::kLeft);
  data.right_detections = &document_->detections(View::kRight);
  data.tracks = &document_->tracks();
  data.ground_truth = &document_->groundTruth();
  try {
    SaveProjectData(LocalPath(path), std::move(project), data);
  } catch (const std::exception& e) {
    *error = ErrorMessage(e);
    return false;
  }
  return true;
}

bool ProjectActions::maybeSaveChanges() {
  if (!isModified() || !prompt_on_close_) return true;
  const QString name =
      project_path_.isEmpty() ? tr("The untitled project") : QFileInfo(project_path_).fileName();
  QMessageBox box(QMessageBox::Warning, tr("Unsaved Changes"),
                  tr("%1 has unsaved changes.").arg(name),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, window_);
  box.setObjectName("UnsavedChangesDialog");
  box.setInformativeText(tr("Save them before going on?"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save();
    case QMessageBox::Discard:
      removeRecoveryFiles();
      return true;
    default:
      return false;
  }
}

// --- export and import ------------------------------------------------------

void ProjectActions::exportDialog() {
  ExportDialog dialog(document_->rig() != nullptr, !document_->selection().isEmpty(), window_);
  if (dialog.exec() != QDialog::Accepted) return;
  TrackSelection selection;
  selection.kind = dialog.selectionKind();
  if (selection.kind == TrackSelection::Kind::kIds) {
    selection.ids.assign(document_->selection().begin(), document_->selection().end());
    std::sort(selection.ids.begin(), selection.ids.end());
  }
  exportTracks(dialog.path(), dialog.format(), selection);
}

bool ProjectActions::exportTracks(const QString& path, TracksFormat format,
                                  const TrackSelection& selection) {
  TracksMetadata metadata;
  metadata.software_version = kSwarmTrackVersion;
  if (const StereoRig* rig = document_->rig()) {
    metadata.rig = *rig;
    metadata.units = rig->units;
  }
  metadata.parameters =
      RunParametersJson(document_->detectionOptions(), document_->reconstructionOptions());
  QStringList written;
  try {
    for (const std::string& file :
         ExportTracks(LocalPath(path), format, document_->tracks(), selection, metadata)) {
      written << QFile::decodeName(file.c_str());
    }
  } catch (const std::exception& error) {
    showError(tr("Could not export the tracks"),
              tr("Could not export the tracks to %1:\n\n%2").arg(path, ErrorMessage(error)));
    return false;
  }
  window_->statusBar()->showMessage(
      tr("Exported to %1 (%2).")
          .arg(written.join(", "), QString::fromLatin1(TracksFormatName(format))),
      5000);
  return true;
}

std::optional<TracksFormat> ProjectActions::DetectTracksFormat(const QString& path) {
  std::ifstream in(LocalPath(path), std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line)) return std::nullopt;
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte order mark
  auto starts = [&line](const char* prefix) { return line.rfind(prefix, 0) == 0; };
  if (starts("track_id")) return TracksFormat::kCsv;
  if (starts("pt1_cam1_")) return TracksFormat::kXypts;
  if (starts("pt1_")) return TracksFormat::kXyzpts;
  if (starts("{")) return TracksFormat::kJson;
  return std::nullopt;
}

void ProjectActions::importDialog() {
  const QString path = QFileDialog::getOpenFileName(
      window_, tr("Import Tracks"), {},
      tr("Tracks CSV or DLTdv8 xyzpts/xypts (*.csv);;JSON tracks (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  const auto format = DetectTracksFormat(path);
  if (!format) {
    showError(tr("Could not import the tracks"),
              tr("%1 is neither a tracks CSV (header track_id,frame,...) nor a DLTdv8 file "
                 "(pt1_X,... or pt1_cam1_X,...).\n\nNothing was changed.")
                  .arg(path));
    return;
  }
  importTracks(path, *format);
}

bool ProjectActions::importTracks(const QString& path, TracksFormat format) {
  if (document_->isReadOnly()) {
    showError(tr("Could not import the tracks"), document_->readOnlyText());
    return false;
  }
  // Read off the GUI thread, with the document's rig copied for the worker.
  std::optional<StereoRig> rig;
  if (document_->rig()) rig = *document_->rig();
  QString problem;
  std::optional<TrackSet> read = window_->fileReads()->read<TrackSet>(
      QFileInfo(path).fileName(),
      [file = LocalPath(path), format, rig] {
        return ImportTracks(file, format, rig ? &*rig : nullptr);
      },
      &problem);
  if (!read) {
    reportUnread(path, problem, tr("Could not import the tracks"),
                 tr("Could not import the tracks from %1:\n\n%2\n\nNothing was changed."));
    return false;
  }
  TrackSet tracks = std::move(*read);
  const int count = static_cast<int>(tracks.size());
  document_->replaceTracks(std::move(tracks), tr("Import Tracks"));
  window_->statusBar()->showMessage(
      tr("Imported %n track(s) from %1.", nullptr, count).arg(QFileInfo(path).fileName()), 5000);
  return true;
}

// --- autosave and recovery --------------------------------------------------

void ProjectActions::setAutosaveInterval(int milliseconds) {
  autosave_timer_->setInterval(std::max(milliseconds, 10));
}

int ProjectActions::autosaveInterval() const { return autosave_timer_->interval(); }

QString ProjectActions::recoveryRoot() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath("recovery");
}

void ProjectActions::autosave() {
  if (!isModified() || change_count_ == autosaved_change_count_) return;
  if (recovery_folder_.isEmpty()) {
    const QString folder = QDir(recoveryRoot())
                               .filePath(QStringLiteral("session-%1-%2")
                                             .arg(QApplication::applicationPid())
                                             .arg(QDateTime::currentMSecsSinceEpoch()));
    if (!QDir().mkpath(folder)) {
      window_->statusBar()->showMessage(tr("Autosave failed: cannot create %1").arg(folder), 5000);
      return;
    }
    // The lock tells other windows this folder is alive; a crash leaves it stale.
    recovery_lock_ = std::make_unique<QLockFile>(QDir(folder).filePath(kLockName));
    recovery_lock_->setStaleLockTime(0);
    recovery_lock_->tryLock(0);
    recovery_folder_ = folder;
  }
  QString error;
  if (!writeProject(QDir(recovery_folder_).filePath(kRecoveryProject), true, &error)) {
    window_->statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 5000);
    return;
  }
  autosaved_change_count_ = change_count_;
  emit autosaved(recovery_folder_);
}

void ProjectActions::removeRecoveryFiles() {
  if (recovery_folder_.isEmpty()) return;
  recovery_lock_.reset();  // unlocks and removes the lock file
  QDir(recovery_folder_).removeRecursively();
  recovery_folder_.clear();
  autosaved_change_count_ = -1;
}

bool ProjectActions::offerRecovery(RecoveryChoice choice) {
  struct Orphan {
    QString folder;
    QDateTime time;
    std::unique_ptr<QLockFile> lock;
  };
  std::vector<Orphan> orphans;
  const QFileInfoList folders =
      QDir(recoveryRoot()).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Time);
  for (const QFileInfo& folder : folders) {
    if (folder.absoluteFilePath() == QFileInfo(recovery_folder_).absoluteFilePath()) continue;
    auto lock = std::make_unique<QLockFile>(QDir(folder.absoluteFilePath()).filePath(kLockName));
    lock->setStaleLockTime(0);
    // Locked = a running SwarmTrack's; a dead process's lock is taken over.
    if (!lock->tryLock(0)) continue;
    const QFileInfo project(QDir(folder.absoluteFilePath()).filePath(kRecoveryProject));
    orphans.push_back({folder.absoluteFilePath(),
                       project.exists() ? project.lastModified() : QDateTime(), std::move(lock)});
  }
  std::sort(orphans.begin(), orphans.end(),
            [](const Orphan& a, const Orphan& b) { return a.time > b.time; });
  auto remove_all = [&orphans] {
    for (Orphan& orphan : orphans) {
      orphan.lock.reset();
      QDir(orphan.folder).removeRecursively();
    }
  };
  if (orphans.empty() || !orphans.front().time.isValid()) {
    remove_all();
    return false;
  }
  const QString file = QDir(orphans.front().folder).filePath(kRecoveryProject);
  Project project;
  try {
    project = ReadProject(LocalPath(file));
  } catch (const std::exception& error) {
    showError(tr("Could not restore the unsaved work"),
              tr("The recovery file %1 cannot be read:\n\n%2").arg(file, ErrorMessage(error)));
    return false;
  }
  const QString original = FromPath(project.recovery_of);
  if (choice == RecoveryChoice::kAsk) {
    QMessageBox box(
        QMessageBox::Question, tr("Restore Unsaved Work"),
        tr("SwarmTrack did not close properly. Restore the unsaved changes of %1 "
           "from %2?")
            .arg(original.isEmpty() ? tr("an untitled project") : QFileInfo(original).fileName(),
                 QLocale().toString(orphans.front().time, QLocale::ShortFormat)),
        QMessageBox::NoButton, window_);
    box.setObjectName("RecoveryDialog");
    QPushButton* restore = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
    box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(restore);
    box.exec();
    choice = box.clickedButton() == restore ? RecoveryChoice::kRestore : RecoveryChoice::kDiscard;
  }
  if (choice == RecoveryChoice::kDiscard) {
    remove_all();
    return false;
  }
  if (!applyProject(project, file, original,
                    original.isEmpty() ? QString() : QFileInfo(original).fileName())) {
    return false;
  }
  remove_all();
  // The restored state differs from the project file until it is saved.
  changed_outside_undo_ = true;
  window_->updateWindowTitle();
  window_->statusBar()->showMessage(tr("Restored the unsaved work from %1.").arg(file), 5000);
  autosave();  // keep a recovery copy of what is now only in memory
  return true;
}

}  // namespace swarmtrack
