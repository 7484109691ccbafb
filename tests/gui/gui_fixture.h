#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/tracks/track_set.h"

#include <opencv2/core.hpp>

#include <functional>
#include <vector>

class QWidget;

namespace swarmtrack {

class Document;

// A small synthetic stereo sequence for GUI tests: helix-like tracks in the
// unit cube seen by the protocol rig (with some lens distortion), their exact
// projections as detections, and images with a dark disc per detection.
struct GuiFixture {
  StereoRig rig;
  TrackSet tracks;
  DetectionSequence left, right;
  std::vector<cv::Mat> left_images, right_images;
};

// Tracks 0..num_tracks-1; track i is present in frames [i % 7, frames - 1 - i % 5].
GuiFixture MakeHelixFixture(int num_tracks, int frames, bool with_images);

// Puts everything into the document: rig, in-memory frame sources,
// detections and tracks.
void LoadFixture(const GuiFixture& fixture, Document* document);

// Runs `answer` on the next modal dialog as soon as it shows (a dialog
// opened with exec() blocks the test until it is answered).
void AnswerNextModal(const std::function<void(QWidget*)>& answer);

}  // namespace swarmtrack
