#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_edits.h"
#include "core/tracks/track_set.h"

#include <QSet>
#include <QString>
#include <QUndoCommand>

#include <memory>
#include <optional>

namespace swarmtrack {

class Document;

// Merge ids of every command that merges (QUndoCommand::id); one enum so
// they never collide. Commands that never merge return -1.
enum class CommandId : int {
  kMovePoint = 1,  // the steps of one drag of a point marker
};

// Replaces the whole track set, e.g. with the result of a run. Redo and undo
// swap the stored set with the document's, so both directions are O(1).
class ReplaceTracksCommand : public QUndoCommand {
 public:
  ReplaceTracksCommand(Document* document, TrackSet tracks, const QString& text,
                       QUndoCommand* parent = nullptr);

  void redo() override;
  void undo() override;

 private:
  Document* document_;
  TrackSet other_;
};

// Another rig for the project (Open Calibration, the calibration wizard's
// "Use it in the current project"): the rig and its file and, when given,
// the tracks made for it (re-triangulated, or none), as one undo step.
// Redo and undo swap them with the document's.
class SetRigCommand : public QUndoCommand {
 public:
  SetRigCommand(Document* document, StereoRig rig, const QString& path,
                std::optional<TrackSet> tracks, const QString& text,
                QUndoCommand* parent = nullptr);

  void redo() override;
  void undo() override;

 private:
  void swap();

  Document* document_;
  std::shared_ptr<const StereoRig> rig_;
  QString path_;
  std::optional<TrackSet> tracks_;
};

// One user edit of the tracks (split, merge, swap, move a point, ...): the
// TrackEdit is computed once by the caller; redo applies it and undo reverts
// it, touching only the tracks it names. The selection before the edit comes
// back on undo; `selection_after` (if given) is set on redo. Undo and redo go
// to the frame the edit was made at (the current frame when the command is
// made), so the change is in view, as in CVAT and DLTdv.
class TrackEditCommand : public QUndoCommand {
 public:
  TrackEditCommand(Document* document, TrackEdit edit, const QString& text,
                   std::optional<QSet<TrackId>> selection_after = std::nullopt,
                   QUndoCommand* parent = nullptr);

  void redo() override;
  void undo() override;
  // kMovePoint for the steps of a drag (merge_key >= 0), else -1.
  int id() const override;
  // Steps of the same drag (same merge key) become one undo step.
  bool mergeWith(const QUndoCommand* other) override;

  // Commands with the same key >= 0 merge; a drag takes a fresh key.
  void setMergeKey(qint64 key) { merge_key_ = key; }
  const TrackEdit& edit() const { return edit_; }
  // The frame that undo and redo show.
  FrameIndex frame() const { return frame_; }

 private:
  Document* document_;
  TrackEdit edit_;
  FrameIndex frame_;
  QSet<TrackId> selection_before_;
  std::optional<QSet<TrackId>> selection_after_;
  qint64 merge_key_ = -1;
};

}  // namespace swarmtrack
