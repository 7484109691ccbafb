#include "widgets/image_views/point_edit_tool.h"

#include "core/tracks/track_edits.h"
#include "widgets/document/document.h"
#include "widgets/document/track_style.h"
#include "widgets/image_views/image_overlays.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/stereo_view_panel.h"

#include <QApplication>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QUndoStack>
#include <QWidget>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

constexpr double kPickScreenPixels = 9;   // as the image views pick markers
constexpr double kSnapScreenPixels = 10;  // "a few pixels" on screen, at any zoom

QString ErrorText(const PointEditResult& result) {
  if (std::isnan(result.left_error_px)) return PointEditTool::tr("no 3D");
  return PointEditTool::tr("%1 / %2 px")
      .arg(result.left_error_px, 0, 'f', 2)
      .arg(result.right_error_px, 0, 'f', 2);
}

}  // namespace

// What the tool draws in one view: the pending left click of an added point
// and the reprojection error beside a dragged marker. Fixed size on screen.
class PointEditMarks : public QGraphicsItem {
 public:
  PointEditMarks() {
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(100);
  }

  QRectF boundingRect() const override { return rect_; }
  void setRect(const QRectF& rect) {
    prepareGeometryChange();
    rect_ = rect;
  }
  void setCross(std::optional<QPointF> pixel) {
    cross_ = pixel;
    update();
  }
  void setLabel(const QString& text, const QPointF& pixel) {
    label_ = text;
    label_pixel_ = pixel;
    update();
  }

  // In viewport coordinates, as last painted.
  QRectF labelBox() const { return label_box_; }

  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget* widget) override {
    const QTransform transform = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing, true);
    if (cross_) {
      const QPointF c = transform.map(*cross_);
      painter->setPen(QPen(HoverColor(), 2));
      painter->drawLine(c + QPointF(-10, 0), c + QPointF(-3, 0));
      painter->drawLine(c + QPointF(3, 0), c + QPointF(10, 0));
      painter->drawLine(c + QPointF(0, -10), c + QPointF(0, -3));
      painter->drawLine(c + QPointF(0, 3), c + QPointF(0, 10));
    }
    label_box_ = QRectF();
    if (!label_.isEmpty()) {
      QFont font = painter->font();
      font.setBold(true);
      painter->setFont(font);
      const QSizeF text = painter->fontMetrics().size(Qt::TextSingleLine, label_);
      const QRectF bounds = widget ? QRectF(widget->rect()) : QRectF(painter->viewport());
      label_box_ = PlaceBesideMarker(text + QSizeF(8, 4), transform.map(label_pixel_), bounds);
      painter->setPen(Qt::NoPen);
      painter->setBrush(QColor(0, 0, 0, 170));
      painter->drawRoundedRect(label_box_, 3, 3);
      painter->setPen(SelectionColor());
      painter->drawText(label_box_, Qt::AlignCenter, label_);
    }
    painter->restore();
  }

 private:
  QRectF rect_;
  std::optional<QPointF> cross_;
  QString label_;
  QPointF label_pixel_;
  QRectF label_box_;
};

QRectF PlaceBesideMarker(const QSizeF& size, const QPointF& marker, const QRectF& bounds) {
  constexpr double kGap = 12;
  QRectF box(marker + QPointF(kGap, kGap / 2), size);
  if (box.right() > bounds.right()) box.moveRight(marker.x() - kGap);
  if (box.bottom() > bounds.bottom()) box.moveBottom(marker.y() - kGap / 2);
  if (box.left() < bounds.left()) box.moveLeft(bounds.left());
  if (box.top() < bounds.top()) box.moveTop(bounds.top());
  return box;
}

PointEditTool::PointEditTool(Document* document, StereoViewPanel* views, QObject* parent)
    : QObject(parent), document_(document), views_(views) {
  for (View view : {View::kLeft, View::kRight}) {
    ImageView* image_view = views_->imageView(view);
    image_view->viewport()->installEventFilter(this);
    image_view->installEventFilter(this);
    auto* marks = new PointEditMarks;
    // Wide enough for a label beside a marker near the image edge.
    marks->setRect(image_view->sceneRect());
    image_view->scene()->addItem(marks);
    marks_[ViewIndex(view)] = marks;
    connect(image_view->scene(), &QGraphicsScene::sceneRectChanged, this,
            [marks](const QRectF& rect) { marks->setRect(rect); });
  }
  connect(document_, &Document::currentFrameChanged, this, [this] {
    // The left click belongs to the frame it was made in.
    if (state_ == State::kAddRight) setState(State::kAddLeft);
    if (drag_.pressed) endDrag();
  });
  connect(document_, &Document::tracksChanged, this, [this] {
    if (drag_.pressed) endDrag();
  });
  // Clicks and drags belong to the project they were made in.
  connect(document_, &Document::contentsReplaced, this, [this] {
    setGroundTruthMode(false);
    setAdding(false);
  });
}

double PointEditTool::snapRadius(const ImageView* view) const {
  return kSnapScreenPixels / std::max(view->zoom(), 1e-6);
}

ImageView* PointEditTool::viewOf(QObject* watched) const {
  for (View view : {View::kLeft, View::kRight}) {
    ImageView* image_view = views_->imageView(view);
    if (watched == image_view || watched == image_view->viewport()) return image_view;
  }
  return nullptr;
}

bool PointEditTool::eventFilter(QObject* watched, QEvent* event) {
  ImageView* view = viewOf(watched);
  if (!view) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      return watched == view->viewport() && mousePress(view, static_cast<QMouseEvent*>(event));
    case QEvent::MouseMove:
      return watched == view->viewport() && mouseMove(view, static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonRelease:
      return watched == view->viewport() && mouseRelease(view, static_cast<QMouseEvent*>(event));
    case QEvent::KeyPress:
      if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape && isAdding() && !ground_truth_) {
        setAdding(false);
        return true;
      }
      return false;
    default:
      return false;
  }
}

bool PointEditTool::mousePress(ImageView* view, QMouseEvent* event) {
  if (isAdding()) {
    if (event->button() == Qt::RightButton) {
      // Right click takes back the left click.
      if (state_ == State::kAddRight) setState(State::kAddLeft);
      return true;
    }
    if (event->button() != Qt::LeftButton) return false;  // middle button still pans
    add_pressed_ = true;
    add_press_position_ = event->pos();
    return true;
  }
  if (event->button() != Qt::LeftButton || !view->markerLayer()->isVisible()) return false;
  if (event->modifiers() & Qt::ControlModifier) return false;  // Ctrl-click toggles selection
  const QPointF point = view->mapToScene(event->pos());
  const TrackId id =
      view->markerLayer()->trackAt(point, kPickScreenPixels / std::max(view->zoom(), 1e-6));
  if (id < 0) return false;  // not on a marker: the view pans or selects
  if (document_->isReadOnly()) {
    emit message(document_->readOnlyText());
    return false;  // the press selects, as on a read-only project it should
  }
  const std::optional<QPointF> marker = view->markerLayer()->markerOf(id);
  drag_ = Drag();
  drag_.pressed = true;
  drag_.view = view;
  drag_.track = id;
  drag_.frame = document_->currentFrame();
  drag_.press_position = event->pos();
  drag_.offset = marker ? *marker - point : QPointF();
  return true;
}

bool PointEditTool::mouseMove(ImageView* view, QMouseEvent* event) {
  if (isAdding()) return add_pressed_;
  if (!drag_.pressed || view != drag_.view) return false;
  if (!drag_.active) {
    if ((event->pos() - drag_.press_position).manhattanLength() <
        QApplication::startDragDistance()) {
      return true;
    }
    if (!document_->rig()) {
      emit message(tr("Open a calibration first: points are moved in both views."));
      drag_.pressed = false;
      return true;
    }
    drag_.active = true;
    drag_.key = next_drag_key_++;
    view->viewport()->setCursor(Qt::SizeAllCursor);
  }
  dragTo(view, event->pos(), !(event->modifiers() & Qt::ShiftModifier));
  return true;
}

bool PointEditTool::mouseRelease(ImageView* view, QMouseEvent* event) {
  if (isAdding()) {
    if (event->button() != Qt::LeftButton || !add_pressed_) return isAdding();
    add_pressed_ = false;
    if ((event->pos() - add_press_position_).manhattanLength() >
        QApplication::startDragDistance()) {
      return true;  // not a click
    }
    clickToAdd(view->view(), view->mapToScene(event->pos()),
               !(event->modifiers() & Qt::ShiftModifier));
    return true;
  }
  if (!drag_.pressed || event->button() != Qt::LeftButton) return false;
  if (!drag_.active && view == drag_.view) {
    // A click on a marker without moving selects its track, as before.
    document_->setSelection({drag_.track});
  }
  endDrag();
  return true;
}

void PointEditTool::dragTo(ImageView* view, const QPoint& viewport_point, bool snap) {
  const StereoRig* rig = document_->rig();
  if (!rig || document_->currentFrame() != drag_.frame) return;
  const QPointF pixel = view->mapToScene(viewport_point) + drag_.offset;
  PointEditOptions options;
  options.snap_radius_px = snap ? snapRadius(view) : 0.0;
  const std::vector<Detection>& detections = document_->detectionsAt(view->view(), drag_.frame);
  const QString text = tr("Move the %1 point of track %2 at frame %3")
                           .arg(view->view() == View::kLeft ? tr("left") : tr("right"))
                           .arg(drag_.track)
                           .arg(drag_.frame);
  PointEditResult result;
  const std::optional<QString> refusal = document_->editTracks(
      [&] {
        result = CorrectPoint(document_->tracks(), *rig, drag_.track, drag_.frame, view->view(),
                              Eigen::Vector2d(pixel.x(), pixel.y()), &detections, options);
        return std::move(result.edit);
      },
      text, QSet<TrackId>{drag_.track}, drag_.key);
  if (refusal) {
    drag_label_ = tr("cannot triangulate");
    drag_label_pixel_ = pixel;
    updateMarks();
    emit message(*refusal);
    return;
  }

  const Eigen::Vector2d& stored =
      view->view() == View::kLeft ? result.point.left : result.point.right;
  drag_label_pixel_ = QPointF(stored.x(), stored.y());
  const int snapped = view->view() == View::kLeft ? result.left_snapped : result.right_snapped;
  drag_label_ = ErrorText(result);
  if (snapped >= 0) drag_label_ += tr("  (snapped)");
  updateMarks();
  // The other view draws this point's epipolar curve while it moves.
  HoverTarget hover;
  hover.kind = HoverTarget::Kind::kTrack;
  hover.view = view->view();
  hover.track = drag_.track;
  hover.pixel = drag_label_pixel_;
  document_->setHover(hover);
  emit message(tr("Track %1, frame %2: reprojection error %3 (Shift: no snapping)")
                   .arg(drag_.track)
                   .arg(drag_.frame)
                   .arg(ErrorText(result)));
}

void PointEditTool::endDrag() {
  if (drag_.view) drag_.view->viewport()->unsetCursor();
  const bool was_active = drag_.active;
  drag_ = Drag();
  drag_label_.clear();
  updateMarks();
  if (was_active) document_->setHover({});
}

void PointEditTool::setAdding(bool adding) {
  if (adding == isAdding()) return;
  if (!adding && ground_truth_) {
    setGroundTruthMode(false);
    return;
  }
  setState(adding ? State::kAddLeft : State::kIdle);
}

void PointEditTool::setGroundTruthMode(bool on) {
  if (on == ground_truth_) return;
  ground_truth_ = on;
  setState(on ? State::kAddLeft : State::kIdle);
  emit groundTruthModeChanged(on);
}

void PointEditTool::startNewTrack() {
  new_track_pending_ = true;
  document_->clearSelection();
  if (!isAdding()) {
    setState(State::kAddLeft);
  } else {
    promptForClick();
  }
}

void PointEditTool::setState(State state) {
  const bool was_adding = isAdding();
  state_ = state;
  if (state != State::kAddRight) {
    pending_left_.reset();
    views_->imageView(View::kRight)->epipolarLayer()->unpin();
  }
  if (state == State::kIdle) new_track_pending_ = false;
  for (View view : {View::kLeft, View::kRight}) {
    QWidget* viewport = views_->imageView(view)->viewport();
    if (state == State::kIdle) {
      viewport->unsetCursor();
    } else {
      viewport->setCursor(Qt::CrossCursor);
    }
  }
  updateMarks();
  promptForClick();
  if (was_adding != isAdding()) emit addingChanged(isAdding());
}

void PointEditTool::promptForClick() {
  const QString target = new_track_pending_ || document_->selection().size() != 1
                             ? tr("a new track")
                             : tr("track %1").arg(*document_->selection().begin());
  switch (state_) {
    case State::kIdle:
      emit message({});
      break;
    case State::kAddLeft:
      emit message(
          tr("Add to %1: click the object in the left view (Shift: no snapping)").arg(target));
      break;
    case State::kAddRight:
      emit message(tr("Add to %1: click it in the right view, on the epipolar curve "
                      "(right click: redo the left click)")
                       .arg(target));
      break;
  }
}

void PointEditTool::clickToAdd(View which, const QPointF& pixel, bool snap) {
  if (!isAdding()) return;
  if (document_->isReadOnly()) {
    emit message(document_->readOnlyText());
    return;
  }
  ImageView* view = views_->imageView(which);
  const StereoRig* rig = document_->rig();
  if (!rig || !rig->HasMetric()) {
    emit message(tr("Adding points needs a metric calibration."));
    return;
  }
  const FrameIndex frame = document_->currentFrame();
  if (view->view() == View::kLeft) {
    // The left click (or a new left click) of the point.
    QPointF left = pixel;
    if (snap) {
      const auto& detections = document_->detectionsAt(View::kLeft, frame);
      const int index =
          NearestDetection(detections, Eigen::Vector2d(pixel.x(), pixel.y()), snapRadius(view));
      if (index >= 0) left = QPointF(detections[index].x, detections[index].y);
    }
    pending_left_ = left;
    state_ = State::kAddRight;
    views_->imageView(View::kRight)->epipolarLayer()->pin(View::kLeft, left);
    updateMarks();
    promptForClick();
    return;
  }
  if (state_ != State::kAddRight || !pending_left_) {
    emit message(tr("Click the object in the left view first."));
    return;
  }
  std::optional<TrackId> target;
  if (!new_track_pending_ && document_->selection().size() == 1) {
    target = *document_->selection().begin();
  }
  PointEditOptions options;
  options.snap_radius_px = snap ? snapRadius(view) : 0.0;
  options.epipolar_tolerance_px = std::max(document_->epipolarTolerance(), 1.0);
  // AddPoint gives a new track tracks.NextFreeId().
  const TrackId id = target ? *target : document_->tracks().NextFreeId();
  const QString text = target ? tr("Add a point to track %1 at frame %2").arg(id).arg(frame)
                              : tr("Create track %1 at frame %2").arg(id).arg(frame);
  PointEditResult result;
  const std::optional<QString> refusal = document_->editTracks(
      [&] {
        result = AddPoint(document_->tracks(), *rig, target, frame,
                          Eigen::Vector2d(pending_left_->x(), pending_left_->y()),
                          Eigen::Vector2d(pixel.x(), pixel.y()),
                          &document_->detectionsAt(View::kLeft, frame),
                          &document_->detectionsAt(View::kRight, frame), options);
        return std::move(result.edit);
      },
      text, QSet<TrackId>{id});
  if (refusal) {
    emit message(*refusal);
    return;
  }
  new_track_pending_ = false;
  const QString done = (target ? tr("Added a point to track %1 at frame %2: reprojection error %3")
                               : tr("Created track %1 at frame %2: reprojection error %3"))
                           .arg(id)
                           .arg(frame)
                           .arg(ErrorText(result));
  if (ground_truth_) {
    setState(State::kAddLeft);
    if (frame + 1 < document_->frameCount()) document_->setCurrentFrame(frame + 1);
  } else {
    setState(State::kIdle);
  }
  emit message(done);
}

QRectF PointEditTool::dragLabelBox(View view) const { return marks_[ViewIndex(view)]->labelBox(); }

void PointEditTool::updateMarks() {
  for (View view : {View::kLeft, View::kRight}) {
    PointEditMarks* marks = marks_[ViewIndex(view)];
    marks->setCross(view == View::kLeft ? pending_left_ : std::nullopt);
    const bool dragged_here = drag_.active && drag_.view == views_->imageView(view);
    marks->setLabel(dragged_here ? drag_label_ : QString(), drag_label_pixel_);
  }
}

}  // namespace swarmtrack
