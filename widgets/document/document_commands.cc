#include "widgets/document/document_commands.h"

#include "widgets/document/document.h"

namespace swarmtrack {

ReplaceTracksCommand::ReplaceTracksCommand(Document* document, TrackSet tracks, const QString& text,
                                           QUndoCommand* parent)
    : QUndoCommand(text, parent), document_(document), other_(std::move(tracks)) {}

void ReplaceTracksCommand::redo() { document_->swapTracks(other_); }

void ReplaceTracksCommand::undo() { document_->swapTracks(other_); }

SetRigCommand::SetRigCommand(Document* document, StereoRig rig, const QString& path,
                             std::optional<TrackSet> tracks, const QString& text,
                             QUndoCommand* parent)
    : QUndoCommand(text, parent),
      document_(document),
      rig_(std::make_shared<const StereoRig>(std::move(rig))),
      path_(path),
      tracks_(std::move(tracks)) {}

void SetRigCommand::redo() { swap(); }

void SetRigCommand::undo() { swap(); }

void SetRigCommand::swap() {
  // The rig first: views that redraw the tracks read it.
  document_->swapRig(rig_, path_);
  if (tracks_) document_->swapTracks(*tracks_);
}

TrackEditCommand::TrackEditCommand(Document* document, TrackEdit edit, const QString& text,
                                   std::optional<QSet<TrackId>> selection_after,
                                   QUndoCommand* parent)
    : QUndoCommand(text, parent),
      document_(document),
      edit_(std::move(edit)),
      frame_(document->currentFrame()),
      selection_before_(document->selection()),
      selection_after_(std::move(selection_after)) {}

void TrackEditCommand::redo() {
  document_->applyTrackEdit(edit_, false);
  if (selection_after_) document_->setSelection(*selection_after_);
  document_->setCurrentFrame(frame_);  // a no-op when the edit is first made
}

void TrackEditCommand::undo() {
  document_->applyTrackEdit(edit_, true);
  document_->setSelection(selection_before_);
  document_->setCurrentFrame(frame_);
}

int TrackEditCommand::id() const {
  return merge_key_ >= 0 ? static_cast<int>(CommandId::kMovePoint) : -1;
}

bool TrackEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const TrackEditCommand*>(other);
  if (!next || next->merge_key_ != merge_key_ || merge_key_ < 0) return false;
  edit_ = ComposeEdits(edit_, next->edit_);
  if (next->selection_after_) selection_after_ = next->selection_after_;
  return true;
}

}  // namespace swarmtrack
