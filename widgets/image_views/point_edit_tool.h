#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <QObject>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <array>
#include <optional>

class QMouseEvent;

namespace swarmtrack {

class Document;
class ImageView;
class PointEditMarks;
class StereoViewPanel;

// Where a label of `size` goes beside a marker at `marker` (viewport
// coordinates): below right of it, flipped to the left or above where it would
// leave `bounds`, and moved inside them as a last resort, so that a marker at
// the view's edge keeps its whole label in view.
QRectF PlaceBesideMarker(const QSizeF& size, const QPointF& marker, const QRectF& bounds);

// Hand editing of track points in the two image views, through the
// Document's undo stack:
// - drag a track's marker to correct that view's image position: the point
//   is re-triangulated live, its reprojection error is shown beside the
//   marker, it snaps to the nearest detection (Shift: no snapping), and the
//   whole drag is one undo step;
// - add a point with two clicks: left view, then right view (the left
//   point's epipolar curve is drawn there; the click snaps to detections near
//   the curve). The point goes to the selected track, or to a new track.
// In ground-truth mode adding never ends: after both clicks the frame
// advances and the next point goes to the same track.
class PointEditTool : public QObject {
  Q_OBJECT

 public:
  enum class State { kIdle, kAddLeft, kAddRight };

  PointEditTool(Document* document, StereoViewPanel* views, QObject* parent = nullptr);

  State state() const { return state_; }
  bool isAdding() const { return state_ != State::kIdle; }
  bool isDragging() const { return drag_.active; }
  bool groundTruthMode() const { return ground_truth_; }
  // The left click of the point being added, until the right click.
  std::optional<QPointF> pendingLeft() const { return pending_left_; }
  // Snapping radius in image pixels for a view at its current zoom.
  double snapRadius(const ImageView* view) const;
  // The text shown beside the dragged marker (empty when not dragging).
  QString dragLabel() const { return drag_label_; }
  // Where that text was last drawn in the view's viewport (empty when none).
  QRectF dragLabelBox(View view) const;

  // One click of the add flow at an image position of a view, as a mouse
  // click there does (for scripted screenshots and tools).
  void clickToAdd(View view, const QPointF& pixel, bool snap);

 public slots:
  // Starts (or stops) the two-click flow for one point.
  void setAdding(bool adding);
  void setGroundTruthMode(bool on);
  // The next added point starts a new track (and deselects the current one).
  void startNewTrack();

 signals:
  void addingChanged(bool adding);
  void groundTruthModeChanged(bool on);
  // A one-line status for the status bar: what to click next, or a refusal.
  void message(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  ImageView* viewOf(QObject* watched) const;
  bool mousePress(ImageView* view, QMouseEvent* event);
  bool mouseMove(ImageView* view, QMouseEvent* event);
  bool mouseRelease(ImageView* view, QMouseEvent* event);
  void dragTo(ImageView* view, const QPoint& viewport_point, bool snap);
  void endDrag();
  void setState(State state);
  void updateMarks();
  void promptForClick();

  Document* document_;
  StereoViewPanel* views_;
  std::array<PointEditMarks*, 2> marks_{};
  State state_ = State::kIdle;
  bool ground_truth_ = false;
  bool new_track_pending_ = false;
  std::optional<QPointF> pending_left_;

  struct Drag {
    bool pressed = false;  // left button went down on a marker
    bool active = false;   // moved far enough to be a drag
    ImageView* view = nullptr;
    TrackId track = -1;
    FrameIndex frame = 0;
    QPoint press_position;
    QPointF offset;  // marker centre minus the pressed image point
    qint64 key = 0;  // merge key of this drag's commands
  };
  Drag drag_;
  qint64 next_drag_key_ = 1;
  QString drag_label_;
  QPointF drag_label_pixel_;

  // Add clicks that move less than this (screen pixels) count as clicks.
  bool add_pressed_ = false;
  QPoint add_press_position_;
};

}  // namespace swarmtrack
