#pragma once

#include "core/base/error.h"
#include "core/detection/blob_detector.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/tracks/track_edits.h"
#include "core/tracks/track_set.h"
#include "widgets/tasks/frame_prefetcher.h"

#include <QImage>
#include <QObject>
#include <QPointF>
#include <QSet>
#include <QString>

#include <array>
#include <functional>
#include <memory>
#include <optional>

class QUndoStack;

namespace swarmtrack {

// The index of a camera into per-camera arrays.
inline int ViewIndex(View view) { return static_cast<int>(view); }

// What the pointer rests on in one of the image views. Every view draws the
// hovered item; the other image view also draws its epipolar curve.
struct HoverTarget {
  enum class Kind { kNone, kDetection, kTrack };
  Kind kind = Kind::kNone;
  View view = View::kLeft;   // the image view the pointer is in
  int detection_index = -1;  // kDetection: index in the current frame's detections
  TrackId track = -1;        // kTrack: the track whose marker is hovered
  QPointF pixel;             // the item's position, distorted pixels of `view`

  bool operator==(const HoverTarget& other) const {
    return kind == other.kind && view == other.view && detection_index == other.detection_index &&
           track == other.track && pixel == other.pixel;
  }
  bool operator!=(const HoverTarget& other) const { return !(*this == other); }
};

// Everything a project puts into the Document. A default-constructed one is
// the empty project (File > Close Project).
struct DocumentContents {
  std::optional<StereoRig> rig;              // none before a calibration is loaded
  QString rig_path;                          // the rig's file; empty when only in memory
  std::shared_ptr<FrameSource> left, right;  // null where a camera has no images
  std::array<DetectionSequence, 2> detections;
  std::array<QString, 2> detections_paths;  // empty when only in memory
  TrackSet tracks;
  TrackSet ground_truth;
  QString ground_truth_path;  // empty when only in memory
  DetectionOptions detection;
  ReconstructionRunOptions reconstruction;
  FrameIndex current_frame = 0;  // clamped to the frames there are
  QSet<TrackId> selection;       // ids that are not tracks are dropped
};

// The one document of the workspace (Tiled/Slicer style): it owns the data,
// the undo stack, the selection, the current frame and the hover. Views
// watch its signals and never talk to each other. Edits go through
// QUndoCommands that refer to tracks by id (see document_commands.h).
class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  QUndoStack* undoStack() const { return undo_stack_; }

  // --- the whole project ----------------------------------------------------
  // Another project replaces this one: every piece of data, the parameters,
  // the current frame and the selection come from `contents`; the hover, the
  // undo history and the prefetched frames of the previous project go. Emits
  // aboutToReplaceContents() first (stop work that reads the old data), then
  // every change signal, then contentsReplaced().
  void replaceContents(DocumentContents contents);

  // --- data ---------------------------------------------------------------
  // The calibration, or nullptr before one is loaded.
  const StereoRig* rig() const { return rig_.get(); }
  const QString& rigPath() const { return rig_path_; }
  // Not undoable, does not check the images: loaders and tests. The GUI's
  // Open Calibration checks with rigMismatchFor() and pushes SetRigCommand.
  void setRig(StereoRig rig, const QString& path);
  // For SetRigCommand only: swaps the rig and its path and announces it.
  void swapRig(std::shared_ptr<const StereoRig>& rig, QString& path);

  // How `rig` (from the file `path`) fails to fit the document's images
  // (RigImageMismatch); nullopt when it fits or there are no images.
  std::optional<Error> rigMismatchFor(const StereoRig& rig, const QString& path) const;
  // The document's own rig does not fit its images (a project file written
  // so, or images replaced under a rig): nullptr when it fits. While there
  // is a mismatch the data is read-only: edits, imports and runs are refused
  // until a rig that fits replaces it.
  const Error* rigMismatch() const { return rig_mismatch_ ? &*rig_mismatch_ : nullptr; }
  bool isReadOnly() const { return rig_mismatch_.has_value(); }
  // Why the data is read-only and how to fix it, translated, for refusals;
  // empty while it is not.
  QString readOnlyText() const;

  // The image sources; nullptr when a camera has none.
  FrameSource* frameSource(View view) const { return sources_[ViewIndex(view)].get(); }
  // Shared, for a worker thread that must keep the source alive while it reads.
  std::shared_ptr<FrameSource> sharedFrameSource(View view) const {
    return sources_[ViewIndex(view)];
  }
  // Both sources at once (they must be replaced together to stay in sync).
  void setFrameSources(std::shared_ptr<FrameSource> left, std::shared_ptr<FrameSource> right);
  // A frame as an 8-bit gray image; null when there is no source or the
  // frame cannot be read (the reason goes to frameError()).
  QImage frameImage(View view, FrameIndex frame) const;
  QString frameError() const { return frame_error_; }
  // Image size of a camera: from its source, else from the rig, else empty.
  QSize imageSize(View view) const;

  const TrackSet& tracks() const { return tracks_; }
  const TrackSet& groundTruth() const { return ground_truth_; }
  const DetectionSequence& detections(View view) const { return detections_[ViewIndex(view)]; }
  // The current frame's detections of one camera (empty past the end).
  const std::vector<Detection>& detectionsAt(View view, FrameIndex frame) const;

  // Loading replaces data outright and clears the undo history, since the
  // old commands refer to tracks that no longer exist.
  void loadTracks(TrackSet tracks);
  // `path` is the file the data came from (saved in project files); empty
  // when the data exists only in memory (a run's result).
  void loadGroundTruth(TrackSet truth, const QString& path = {});
  void loadDetections(View view, DetectionSequence detections, const QString& path = {});
  const QString& groundTruthPath() const { return ground_truth_path_; }
  const QString& detectionsPath(View view) const { return detections_paths_[ViewIndex(view)]; }

  // Replaces the tracks as one undoable step (the result of a run).
  void replaceTracks(TrackSet tracks, const QString& command_text);

  // The one way a user edit of the tracks (the Tracks menu, the point-edit
  // tool, the documentation staging) becomes an undo step: refused while the
  // document is read-only; otherwise `make` computes the edit from the
  // current tracks (core/tracks/track_edits.h; a throw is the refusal) and
  // one TrackEditCommand named `text` is pushed. `selection_after` is set on
  // redo; steps with the same `merge_key` >= 0 (one drag) merge into one.
  // Returns the refusal in words, or nullopt when the edit was made.
  std::optional<QString> editTracks(const std::function<TrackEdit()>& make, const QString& text,
                                    std::optional<QSet<TrackId>> selection_after = std::nullopt,
                                    qint64 merge_key = -1);

  // For QUndoCommands only: applies an edit and announces it.
  void swapTracks(TrackSet& other);
  // For QUndoCommands only: applies (or reverts) a TrackEdit and announces it
  // with tracksEdited(), so views update only the tracks it touches. Throws
  // Error(kInvalidArgument), changing nothing, if the edit does not fit.
  void applyTrackEdit(const TrackEdit& edit, bool revert);

  // Number of frames: the longest of inputs, detections and tracks; >= 1.
  int frameCount() const;

  // --- current frame ----------------------------------------------------------
  FrameIndex currentFrame() const { return current_frame_; }
  // Clamped to [0, frameCount() - 1].
  void setCurrentFrame(FrameIndex frame);

  // --- selection --------------------------------------------------------------
  const QSet<TrackId>& selection() const { return selection_; }
  bool isSelected(TrackId id) const { return selection_.contains(id); }
  // Ids that are not tracks are dropped.
  void setSelection(const QSet<TrackId>& ids);
  void clearSelection() { setSelection({}); }

  // --- hover ------------------------------------------------------------------
  const HoverTarget& hover() const { return hover_; }
  void setHover(const HoverTarget& hover);

  // Asks every view to bring these tracks into sight (table double-click).
  void requestFocus(const QSet<TrackId>& ids);

  // The epipolar band half-width eps_e in pixels, drawn around curves.
  double epipolarTolerance() const { return epipolar_tolerance_; }

  // --- run parameters (saved in the project file) ------------------------------
  // The Detect and Reconstruct panels are views of these (DocumentOptionsView).
  const DetectionOptions& detectionOptions() const { return detection_options_; }
  void setDetectionOptions(const DetectionOptions& options);
  const ReconstructionRunOptions& reconstructionOptions() const { return reconstruction_options_; }
  void setReconstructionOptions(const ReconstructionRunOptions& options);
  void setEpipolarTolerance(double pixels);

 signals:
  void rigChanged();
  void frameSourcesChanged();
  // The whole track set was replaced (load, run result): rebuild everything.
  void tracksChanged();
  // Only these tracks were changed, created or removed (one edit or undo);
  // an id that is no longer in tracks() was removed. Views that cache
  // per-track data must listen to both signals.
  void tracksEdited(const QSet<TrackId>& ids);
  void groundTruthChanged();
  void detectionsChanged();
  void frameCountChanged(int count);
  void currentFrameChanged(FrameIndex frame);
  void selectionChanged();
  void hoverChanged();
  void focusRequested(const QSet<TrackId>& ids);
  void epipolarToleranceChanged(double pixels);
  void detectionOptionsChanged();
  void reconstructionOptionsChanged();
  // After either of the two above.
  void parametersChanged();
  // replaceContents(): before anything is replaced, and after every change
  // signal of the new contents.
  void aboutToReplaceContents();
  void contentsReplaced();
  // isReadOnly() or rigMismatch() changed.
  void readOnlyChanged(bool read_only);

 private:
  // The frame count of the current data (>= 1).
  int computeFrameCount() const;
  void updateFrameCount();
  // Recomputes rigMismatch() after the rig or the images changed.
  void updateRigMismatch();
  void pruneSelection();

  QUndoStack* undo_stack_ = nullptr;
  std::shared_ptr<const StereoRig> rig_;
  QString rig_path_;
  std::optional<Error> rig_mismatch_;
  std::array<std::shared_ptr<FrameSource>, 2> sources_;
  mutable FramePrefetcher prefetcher_;  // the next frame in the stepping direction
  mutable QString frame_error_;
  TrackSet tracks_;
  TrackSet ground_truth_;
  std::array<DetectionSequence, 2> detections_;
  int frame_count_ = 1;
  FrameIndex current_frame_ = 0;
  QSet<TrackId> selection_;
  HoverTarget hover_;
  double epipolar_tolerance_ = 2.0;
  QString ground_truth_path_;
  std::array<QString, 2> detections_paths_;
  DetectionOptions detection_options_;
  ReconstructionRunOptions reconstruction_options_;
  bool changing_selection_ = false;
  bool changing_frame_ = false;
};

}  // namespace swarmtrack
