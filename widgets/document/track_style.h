#pragma once

#include "core/tracks/track_set.h"

#include <QColor>

namespace swarmtrack {

// One stable colour per track, from a hash of its id, so a track keeps its
// colour across frames, views and sessions.
QColor TrackColor(TrackId id);

// The colour every view uses to highlight selected tracks.
inline QColor SelectionColor() { return QColor(255, 221, 0); }

// The colour of the marks of verified points and tracks in every view.
inline QColor VerifiedColor() { return QColor(70, 220, 110); }

// The colour of hovered items and their epipolar curves.
inline QColor HoverColor() { return QColor(0, 230, 255); }

}  // namespace swarmtrack
