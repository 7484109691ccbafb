#pragma once

#include "core/tracks/track_set.h"

#include <QUndoCommand>

namespace swarmtrack {

class Document;

// Merge ids of every command that merges (QUndoCommand::id); one enum so
// they never collide. Commands that never merge return -1.
enum class CommandId : int {
  kMovePoint = 1,  // consecutive drags of one point (proofreading issue)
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

}  // namespace swarmtrack
