#pragma once

#include "core/tracks/track_edits.h"
#include "core/tracks/track_set.h"

#include <QObject>
#include <QSet>

#include <functional>
#include <optional>
#include <vector>

class QAction;
class QActionGroup;
class QDockWidget;
class QMainWindow;
class QMenu;
class QUndoView;

namespace swarmtrack {

class Document;
class PointEditTool;
class StereoViewPanel;

// The proofreading and ground-truth editing commands of the main window
// (issue 8): Edit > Undo/Redo and the undo history dock, the Tracks menu
// (split, merge, swap, relabel, delete, verify, interpolate, add a point,
// ground-truth mode and its navigation keys) and Help > Keyboard Shortcuts.
// Every edit is one TrackEditCommand on the Document's undo stack. The
// actions carry the object names and shortcuts of notes/s2/menus.md and
// enable themselves from the selection and the current frame.
class EditActions : public QObject {
  Q_OBJECT

 public:
  // Adds its menus and dock to `window`, whose menu bar must already hold
  // the menus named EditMenu, ToolsMenu and HelpMenu.
  EditActions(QMainWindow* window, Document* document, StereoViewPanel* views);

  PointEditTool* pointTool() const { return point_tool_; }
  QDockWidget* undoHistoryDock() const { return history_dock_; }
  QUndoView* undoView() const { return undo_view_; }
  // The method used by Interpolate Gap and by merges that join gaps.
  InterpolationMethod interpolationMethod() const;

  // The edits behind the actions, without dialogs (the actions ask first).
  // Each pushes one command and returns false, with a message, if the core
  // refuses the edit.
  bool splitSelected();
  bool mergeSelected(const MergeOptions& options);
  bool swapSelected();
  bool relabel(TrackId id, std::optional<TrackId> new_id, std::optional<std::string> label);
  bool deleteSelected();
  bool deletePoints(TrackId id, FrameIndex first, FrameIndex last);
  bool setSelectedVerified(bool verified);
  bool interpolateSelectedGap(InterpolationMethod method);

  // Every action of the window that has a shortcut, as (menu path, text,
  // shortcuts) rows sorted by menu; what Help > Keyboard Shortcuts lists.
  struct ShortcutRow {
    QString menu;
    QString text;
    QString shortcuts;
  };
  std::vector<ShortcutRow> shortcutRows() const;

 public slots:
  void showKeyboardShortcuts();

 protected:
  // A Tracks shortcut pressed while its action is disabled (nothing, or the
  // wrong number of tracks, selected) says in the status bar what it needs,
  // instead of doing nothing.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // Why an edit action is disabled, in words; empty when it is not.
  QString disabledReason(const QAction* action) const;
  QAction* addAction(QMenu* menu, const QString& text, const char* name, const QKeySequence& key,
                     const char* icon = nullptr);
  void createEditMenu();
  void createTracksMenu();
  void createHelpEntries();
  void updateActions();
  // Pushes the edit that `make` computes; a refusal shows its message.
  bool push(const std::function<TrackEdit()>& make, const QString& text,
            std::optional<QSet<TrackId>> selection_after = std::nullopt);
  void showRefusal(const QString& message);
  std::vector<TrackId> selectedIds() const;  // sorted
  const Track* singleSelected() const;
  void mergeDialog();
  void relabelDialog();
  void deletePointsDialog();
  void stepTrack(int direction);
  void jumpToTrackEnd(bool last);

  QMainWindow* window_;
  Document* document_;
  StereoViewPanel* views_;
  PointEditTool* point_tool_;
  QDockWidget* history_dock_ = nullptr;
  QUndoView* undo_view_ = nullptr;
  QMenu* tracks_menu_ = nullptr;
  QActionGroup* method_group_ = nullptr;
  MergeOptions merge_options_;  // the merge dialog's last choice

  QAction* split_ = nullptr;
  QAction* merge_ = nullptr;
  QAction* swap_ = nullptr;
  QAction* relabel_ = nullptr;
  QAction* delete_ = nullptr;
  QAction* delete_points_ = nullptr;
  QAction* verify_ = nullptr;
  QAction* interpolate_ = nullptr;
  QAction* add_point_ = nullptr;
  QAction* ground_truth_ = nullptr;
  QAction* new_track_ = nullptr;
  QAction* track_start_ = nullptr;
  QAction* track_end_ = nullptr;
};

}  // namespace swarmtrack
