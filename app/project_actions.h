#pragma once

#include "core/project/project.h"
#include "core/tracks/track_export.h"
#include "widgets/document/document.h"

#include <QObject>
#include <QString>

#include <memory>

class QAction;
class QLockFile;
class QMenu;
class QTimer;

namespace swarmtrack {

class MainWindow;

// File > Open Project / Save Project / Save Project As / Export / Import
// Tracks, the unsaved-changes prompt, and autosave with crash recovery.
//
// Saving is core's SaveProjectData, as for `swarmtrack project`: the tracks
// go to `<name>.tracks.csv` beside the project (plus detections, ground
// truth or a rig that exist only in memory, as `<name>.left-detections.csv`,
// ...), then the project file; a save that fails part-way (disk full, ...)
// puts back every file it had already replaced.
// The project counts as modified while the undo stack is not clean or the
// run parameters changed since the last save or open.
class ProjectActions : public QObject {
  Q_OBJECT

 public:
  enum class RecoveryChoice { kAsk, kRestore, kDiscard };

  // Inserts the actions into `file_menu`: Open/Save/Save As before
  // `insert_before`, Export/Import Tracks before `export_before`.
  ProjectActions(MainWindow* window, QMenu* file_menu, QAction* insert_before,
                 QAction* export_before);
  ~ProjectActions() override;

  QAction* openAction() const { return open_action_; }
  QAction* closeAction() const { return close_action_; }
  QAction* saveAction() const { return save_action_; }
  QAction* saveAsAction() const { return save_as_action_; }
  QAction* exportAction() const { return export_action_; }
  QAction* importAction() const { return import_action_; }

  // The project file, absolute; empty while untitled.
  const QString& projectPath() const { return project_path_; }
  bool isModified() const;

  // What applyProject does when the project's rig does not fit its images.
  enum class OnRigMismatch {
    kOpenReadOnly,  // a saved project: shown read-only until a rig that fits replaces it
    kRefuse,        // New Project: refused, nothing changed
  };
  // Reads the files of `project` (read from `file`, or the folder it stands
  // for), then replaceProject() with `path` and `name`; on error shows it,
  // changes nothing, returns false.
  bool applyProject(const Project& project, const QString& file, const QString& path,
                    const QString& name, OnRigMismatch on_mismatch = OnRigMismatch::kOpenReadOnly);
  // Opens a project: everything is read before anything is replaced; on
  // error shows a dialog naming the file and the problem, changes nothing
  // and returns false. Does not ask about unsaved changes (the menu does).
  bool openProjectFile(const QString& path);
  // Save: to projectPath(), or asks for a path when untitled. False when
  // cancelled or failed (after an error dialog).
  bool save();
  bool saveAs(const QString& path);
  // The one way the window's project is replaced: New Project, Open
  // Project, Close Project, Open Demo, a simulation folder, a restored
  // recovery file and --project all come here. Work on the previous project
  // stops (Document::aboutToReplaceContents), the document takes `contents`
  // with an empty undo history, the previous project's recovery files go,
  // and the window names the project `name`, saved as `path` (empty:
  // untitled, Save asks for a path). `opened` is the project file as read
  // (the frame offsets of its sources). A rig that does not fit the images
  // (only a project file can bring one) is shown in an error dialog, and
  // the project is read-only until a rig that fits replaces it.
  void replaceProject(DocumentContents contents, const QString& path, const QString& name,
                      const Project& opened = Project());
  // File > Close Project: asks about unsaved changes, then leaves an empty,
  // untitled project. False when cancelled.
  bool closeProject();

  // Asks Save / Discard / Cancel when modified; true when the caller may go
  // on (saved or discarded). Asks nothing while prompts are off.
  bool maybeSaveChanges();
  // Scripted runs (--screenshot, --exit-after) close without asking.
  void setPromptOnClose(bool prompt) { prompt_on_close_ = prompt; }
  bool promptOnClose() const { return prompt_on_close_; }

  // Export and import on the document, without dialogs but with error
  // dialogs on failure. Import replaces the tracks as one undoable step; a
  // failed import changes nothing.
  bool exportTracks(const QString& path, TracksFormat format, const TrackSelection& selection);
  bool importTracks(const QString& path, TracksFormat format);
  // The format of a tracks CSV or DLTdv8 file, from its header; nullopt
  // when it is neither.
  static std::optional<TracksFormat> DetectTracksFormat(const QString& path);

  // --- autosave and recovery ------------------------------------------------
  // Milliseconds between autosaves while modified (default one minute).
  void setAutosaveInterval(int milliseconds);
  int autosaveInterval() const;
  // Writes the recovery files now if there are unsaved changes since the last one.
  void autosave();
  // AppDataLocation/recovery: one folder per running window, locked.
  static QString recoveryRoot();
  // This window's recovery folder (exists only once an autosave has run).
  QString recoveryFolder() const { return recovery_folder_; }
  // Looks for recovery files left by a process that ended without closing
  // (its lock is stale) and offers to restore the newest; the others are
  // removed. Returns true when one was restored.
  bool offerRecovery(RecoveryChoice choice);

 signals:
  // After a project was opened, saved or restored.
  void projectFileChanged(const QString& path);
  void autosaved(const QString& folder);

 private:
  void createActions(QMenu* file_menu, QAction* insert_before, QAction* export_before);
  void openDialog();
  void exportDialog();
  void importDialog();
  // Writes the project and its data files (SaveProjectData); for a recovery
  // file the window's project path stays and nothing is marked saved.
  bool writeProject(const QString& path, bool recovery, QString* error);
  // After FileReadTask::read gave nothing: a cancelled read is said in the
  // status bar; a failed one in a dialog, `failure` with %1 = the file's name
  // and %2 = the error.
  void reportUnread(const QString& path, const QString& problem, const QString& title,
                    const QString& failure);
  void removeRecoveryFiles();
  void markChanged();
  void showError(const QString& title, const QString& message);

  MainWindow* window_;
  Document* document_;
  QAction* open_action_ = nullptr;
  QAction* close_action_ = nullptr;
  QAction* save_action_ = nullptr;
  QAction* save_as_action_ = nullptr;
  QAction* export_action_ = nullptr;
  QAction* import_action_ = nullptr;
  QString project_path_;
  // Frame offsets of the opened project's sources (not kept by the Document).
  Project opened_;
  // Parameters edited, or work restored from a recovery file: unsaved
  // changes the undo stack does not know about.
  bool changed_outside_undo_ = false;
  bool loading_ = false;
  bool prompt_on_close_ = true;
  // Changes since start and at the last autosave, to skip needless writes.
  qint64 change_count_ = 0;
  qint64 autosaved_change_count_ = 0;
  QTimer* autosave_timer_ = nullptr;
  QString recovery_folder_;
  std::unique_ptr<QLockFile> recovery_lock_;
};

}  // namespace swarmtrack
