#include "widgets/document_commands.h"

#include "widgets/document.h"

namespace swarmtrack {

ReplaceTracksCommand::ReplaceTracksCommand(Document* document, TrackSet tracks, const QString& text,
                                           QUndoCommand* parent)
    : QUndoCommand(text, parent), document_(document), other_(std::move(tracks)) {}

void ReplaceTracksCommand::redo() { document_->swapTracks(other_); }

void ReplaceTracksCommand::undo() { document_->swapTracks(other_); }

}  // namespace swarmtrack
