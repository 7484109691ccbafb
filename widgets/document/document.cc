#include "widgets/document/document.h"

#include "core/project/rig_fit.h"
#include "widgets/document/document_commands.h"
#include "widgets/document/local_path.h"
#include "widgets/image_views/gray_image.h"

#include <QScopedValueRollback>
#include <QUndoStack>

#include <algorithm>

namespace swarmtrack {

Document::Document(QObject* parent) : QObject(parent), undo_stack_(new QUndoStack(this)) {}

Document::~Document() = default;

void Document::replaceContents(DocumentContents contents) {
  emit aboutToReplaceContents();
  // Everything is in place before the first signal, so no view sees a mix of
  // two projects.
  undo_stack_->clear();
  prefetcher_.Reset();
  frame_error_.clear();
  rig_ = contents.rig ? std::make_shared<const StereoRig>(std::move(*contents.rig)) : nullptr;
  rig_path_ = contents.rig_path;
  sources_ = {std::move(contents.left), std::move(contents.right)};
  detections_ = std::move(contents.detections);
  detections_paths_ = contents.detections_paths;
  tracks_ = std::move(contents.tracks);
  ground_truth_ = std::move(contents.ground_truth);
  ground_truth_path_ = contents.ground_truth_path;
  detection_options_ = contents.detection;
  reconstruction_options_ = contents.reconstruction;
  hover_ = {};
  selection_.clear();
  for (TrackId id : contents.selection) {
    if (tracks_.Find(id)) selection_.insert(id);
  }
  frame_count_ = computeFrameCount();
  current_frame_ = std::clamp(contents.current_frame, 0, frame_count_ - 1);
  const bool was_read_only = isReadOnly();
  rig_mismatch_ = rig_ ? rigMismatchFor(*rig_, rig_path_) : std::nullopt;

  // The parameters first: panels that push their own parameters when the
  // data changes must hold the new ones by then.
  emit detectionOptionsChanged();
  emit reconstructionOptionsChanged();
  emit parametersChanged();
  emit rigChanged();
  emit frameSourcesChanged();
  emit detectionsChanged();
  emit groundTruthChanged();
  emit tracksChanged();
  emit frameCountChanged(frame_count_);
  emit currentFrameChanged(current_frame_);
  emit selectionChanged();
  emit hoverChanged();
  if (was_read_only || isReadOnly()) emit readOnlyChanged(isReadOnly());
  emit contentsReplaced();
}

void Document::setRig(StereoRig rig, const QString& path) {
  rig_ = std::make_shared<const StereoRig>(std::move(rig));
  rig_path_ = path;
  updateRigMismatch();
  emit rigChanged();
}

void Document::swapRig(std::shared_ptr<const StereoRig>& rig, QString& path) {
  std::swap(rig_, rig);
  std::swap(rig_path_, path);
  updateRigMismatch();
  emit rigChanged();
}

std::optional<Error> Document::rigMismatchFor(const StereoRig& rig, const QString& path) const {
  return RigImageMismatch(rig, LocalPath(path), frameSource(View::kLeft),
                          frameSource(View::kRight));
}

QString Document::readOnlyText() const {
  if (!rig_mismatch_) return {};
  return tr("The project is read-only: its calibration does not fit its images.\n\n%1\n\n"
            "Open a calibration that fits (File > Open Calibration) to edit, import or run.")
      .arg(QString::fromStdString(rig_mismatch_->what()));
}

void Document::updateRigMismatch() {
  const bool was_read_only = isReadOnly();
  rig_mismatch_ = rig_ ? rigMismatchFor(*rig_, rig_path_) : std::nullopt;
  if (was_read_only || isReadOnly()) emit readOnlyChanged(isReadOnly());
}

void Document::setFrameSources(std::shared_ptr<FrameSource> left,
                               std::shared_ptr<FrameSource> right) {
  prefetcher_.Reset();
  sources_ = {std::move(left), std::move(right)};
  frame_error_.clear();
  updateFrameCount();
  updateRigMismatch();
  emit frameSourcesChanged();
}

QImage Document::frameImage(View view, FrameIndex frame) const {
  FrameSource* source = frameSource(view);
  if (!source || frame < 0 || frame >= source->FrameCount()) return {};
  prefetcher_.WaitFor(ViewIndex(view), source, frame);
  cv::Mat mat;
  try {
    mat = source->Frame(frame);
  } catch (const std::exception& error) {
    frame_error_ = QString::fromStdString(error.what());
    return {};
  }
  return GrayFrameToQImage(mat);
}

QSize Document::imageSize(View view) const {
  if (FrameSource* source = frameSource(view)) {
    const cv::Size size = source->FrameSize();
    return {size.width, size.height};
  }
  if (rig_) {
    const Camera& camera = CameraOf(*rig_, view);
    return {camera.width, camera.height};
  }
  return {};
}

const std::vector<Detection>& Document::detectionsAt(View view, FrameIndex frame) const {
  static const std::vector<Detection> kNone;
  const auto& frames = detections_[ViewIndex(view)].frames;
  if (frame < 0 || frame >= static_cast<int>(frames.size())) return kNone;
  return frames[frame];
}

void Document::loadTracks(TrackSet tracks) {
  undo_stack_->clear();
  tracks_ = std::move(tracks);
  pruneSelection();
  updateFrameCount();
  emit tracksChanged();
}

void Document::loadGroundTruth(TrackSet truth, const QString& path) {
  ground_truth_ = std::move(truth);
  ground_truth_path_ = path;
  updateFrameCount();
  emit groundTruthChanged();
}

void Document::loadDetections(View view, DetectionSequence detections, const QString& path) {
  detections_[ViewIndex(view)] = std::move(detections);
  detections_paths_[ViewIndex(view)] = path;
  setHover({});
  updateFrameCount();
  emit detectionsChanged();
}

void Document::replaceTracks(TrackSet tracks, const QString& command_text) {
  undo_stack_->push(new ReplaceTracksCommand(this, std::move(tracks), command_text));
}

std::optional<QString> Document::editTracks(const std::function<TrackEdit()>& make,
                                            const QString& text,
                                            std::optional<QSet<TrackId>> selection_after,
                                            qint64 merge_key) {
  if (isReadOnly()) return readOnlyText();
  TrackEdit edit;
  try {
    edit = make();
  } catch (const std::exception& error) {
    return QString::fromStdString(error.what());
  }
  auto* command = new TrackEditCommand(this, std::move(edit), text, std::move(selection_after));
  command->setMergeKey(merge_key);
  undo_stack_->push(command);
  return std::nullopt;
}

void Document::swapTracks(TrackSet& other) {
  std::swap(tracks_, other);
  if (hover_.kind == HoverTarget::Kind::kTrack && !tracks_.Find(hover_.track)) setHover({});
  pruneSelection();
  updateFrameCount();
  emit tracksChanged();
}

void Document::applyTrackEdit(const TrackEdit& edit, bool revert) {
  if (revert) {
    RevertEdit(&tracks_, edit);
  } else {
    ApplyEdit(&tracks_, edit);
  }
  QSet<TrackId> ids;
  for (TrackId id : edit.AffectedIds()) ids.insert(id);
  if (hover_.kind == HoverTarget::Kind::kTrack && !tracks_.Find(hover_.track)) setHover({});
  pruneSelection();
  updateFrameCount();
  emit tracksEdited(ids);
}

int Document::frameCount() const { return frame_count_; }

int Document::computeFrameCount() const {
  int count = 1;
  count = std::max(count, static_cast<int>(tracks_.MaxFrame()) + 1);
  count = std::max(count, static_cast<int>(ground_truth_.MaxFrame()) + 1);
  for (const auto& source : sources_) {
    if (source) count = std::max(count, source->FrameCount());
  }
  for (const DetectionSequence& detections : detections_) {
    count = std::max(count, static_cast<int>(detections.frames.size()));
  }
  return count;
}

void Document::updateFrameCount() {
  const int count = computeFrameCount();
  if (count == frame_count_) return;
  frame_count_ = count;
  emit frameCountChanged(count);
  if (current_frame_ >= count) setCurrentFrame(count - 1);
}

void Document::setCurrentFrame(FrameIndex frame) {
  frame = std::clamp(frame, 0, frame_count_ - 1);
  if (frame == current_frame_ || changing_frame_) return;
  QScopedValueRollback<bool> guard(changing_frame_, true);
  const FrameIndex step = frame - current_frame_;
  current_frame_ = frame;
  // Detection indices are per frame, so a hovered detection means nothing now.
  if (hover_.kind == HoverTarget::Kind::kDetection) setHover({});
  emit currentFrameChanged(frame);
  // Stepping or playing: the views have read this frame, and the next one
  // decodes while they draw. Jumps do not guess.
  if (step == 1 || step == -1) {
    for (View view : {View::kLeft, View::kRight}) {
      prefetcher_.Prefetch(ViewIndex(view), sources_[ViewIndex(view)], frame + step);
    }
  }
}

void Document::setSelection(const QSet<TrackId>& ids) {
  if (changing_selection_) return;
  QSet<TrackId> valid;
  for (TrackId id : ids) {
    if (tracks_.Find(id)) valid.insert(id);
  }
  if (valid == selection_) return;
  QScopedValueRollback<bool> guard(changing_selection_, true);
  selection_ = std::move(valid);
  emit selectionChanged();
}

void Document::pruneSelection() {
  QSet<TrackId> valid;
  for (TrackId id : selection_) {
    if (tracks_.Find(id)) valid.insert(id);
  }
  if (valid.size() == selection_.size()) return;
  selection_ = std::move(valid);
  emit selectionChanged();
}

void Document::setHover(const HoverTarget& hover) {
  if (hover == hover_) return;
  hover_ = hover;
  emit hoverChanged();
}

void Document::requestFocus(const QSet<TrackId>& ids) { emit focusRequested(ids); }

void Document::setEpipolarTolerance(double pixels) {
  if (pixels == epipolar_tolerance_ || !(pixels >= 0)) return;
  epipolar_tolerance_ = pixels;
  emit epipolarToleranceChanged(pixels);
}

void Document::setDetectionOptions(const DetectionOptions& options) {
  detection_options_ = options;
  emit detectionOptionsChanged();
  emit parametersChanged();
}

void Document::setReconstructionOptions(const ReconstructionRunOptions& options) {
  reconstruction_options_ = options;
  emit reconstructionOptionsChanged();
  emit parametersChanged();
}

}  // namespace swarmtrack
