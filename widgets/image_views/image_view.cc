#include "widgets/image_views/image_view.h"

#include "widgets/document/document.h"
#include "widgets/image_views/image_overlays.h"

#include <QApplication>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QMouseEvent>
#include <QScopedValueRollback>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {
constexpr double kMinZoom = 0.02;
constexpr double kMaxZoom = 64;
constexpr double kPickPixels = 9;
}  // namespace

ImageView::ImageView(Document* document, View view, QWidget* parent)
    : QGraphicsView(parent), document_(document), view_(view) {
  setObjectName(view == View::kLeft ? "LeftImageView" : "RightImageView");
  auto* scene = new QGraphicsScene(this);
  // Items span the whole image; an index would only cost time.
  scene->setItemIndexMethod(QGraphicsScene::NoIndex);
  setScene(scene);
  setBackgroundBrush(QColor(24, 26, 30));
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
  setOptimizationFlags(QGraphicsView::DontSavePainterState |
                       QGraphicsView::DontAdjustForAntialiasing);
  setTransformationAnchor(QGraphicsView::NoAnchor);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setDragMode(QGraphicsView::NoDrag);
  setMouseTracking(true);
  setFrameShape(QFrame::NoFrame);
  // Panning is by dragging; scroll bars would only take room.
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

  placeholder_ = scene->addSimpleText(tr("No images"));
  placeholder_->setBrush(QColor(140, 140, 140));
  placeholder_->setFlag(QGraphicsItem::ItemIgnoresTransformations);

  trails_ = new TrailLayer(document_, view_);
  detections_ = new DetectionLayer(document_, view_);
  markers_ = new MarkerLayer(document_, view_);
  epipolar_ = new EpipolarLayer(document_, view_);
  int z = 1;
  for (OverlayLayer* layer :
       std::initializer_list<OverlayLayer*>{trails_, detections_, epipolar_, markers_}) {
    layer->setZValue(z++);
    scene->addItem(layer);
  }

  connect(document_, &Document::currentFrameChanged, this, [this] {
    updateImage();
    trails_->rebuild();
    detections_->rebuild();
    markers_->rebuild();
  });
  connect(document_, &Document::frameSourcesChanged, this, [this] {
    updateSceneRect();
    updateImage();
  });
  connect(document_, &Document::rigChanged, this, [this] {
    updateSceneRect();
    trails_->rebuild();
    markers_->rebuild();
    epipolar_->rebuild();
  });
  connect(document_, &Document::tracksChanged, this, [this] {
    trails_->rebuild();
    markers_->rebuild();
  });
  // The current frame's marks are cheap to redo whole, even for one edited track.
  connect(document_, &Document::tracksEdited, this, [this] {
    trails_->rebuild();
    markers_->rebuild();
  });
  connect(document_, &Document::detectionsChanged, this, [this] { detections_->rebuild(); });
  // The layers draw the selection and the hover from the document: a repaint
  // of the viewport is all they need (not an item update, which the scene
  // would flush as a window repaint of its own).
  connect(document_, &Document::selectionChanged, this, [this] { viewport()->update(); });
  connect(document_, &Document::hoverChanged, this, [this] {
    epipolar_->rebuild();
    viewport()->update();
  });
  connect(document_, &Document::epipolarToleranceChanged, this, [this] { epipolar_->rebuild(); });
  connect(document_, &Document::focusRequested, this, &ImageView::focusOn);

  updateSceneRect();
  updateImage();
}

void ImageView::updateSceneRect() {
  QSize size = document_->imageSize(view_);
  if (size.isEmpty()) size = QSize(800, 600);
  image_size_ = size;
  const QRectF rect(-0.5, -0.5, size.width(), size.height());
  scene()->setSceneRect(rect.adjusted(-size.width() * 0.25, -size.height() * 0.25,
                                      size.width() * 0.25, size.height() * 0.25));
  for (OverlayLayer* layer :
       std::initializer_list<OverlayLayer*>{trails_, detections_, markers_, epipolar_}) {
    layer->setImageRect(rect);
  }
  placeholder_->setPos(rect.center());
  if (fitted_) fitToWindow();
}

void ImageView::updateImage() {
  const QImage image = document_->frameImage(view_, document_->currentFrame());
  if (image.isNull()) {
    // A dark frame of the right size keeps the overlays in place.
    frame_ = QPixmap(image_size_);
    frame_.fill(QColor(40, 42, 46));
    viewport()->update();
    placeholder_->setVisible(true);
    placeholder_->setText(document_->frameSource(view_)
                              ? tr("Frame %1 cannot be read").arg(document_->currentFrame())
                              : tr("No images"));
    return;
  }
  placeholder_->setVisible(false);
  frame_ = QPixmap::fromImage(image);
  viewport()->update();
}

void ImageView::drawBackground(QPainter* painter, const QRectF& rect) {
  QGraphicsView::drawBackground(painter, rect);
  if (frame_.isNull()) return;
  // Pixel centres at integer coordinates, as in OpenCV and formats.md.
  painter->drawPixmap(QPointF(-0.5, -0.5), frame_);
}

double ImageView::zoom() const { return transform().m11(); }

QPoint ImageView::viewportPointOf(const QPointF& image_point) const {
  return mapFromScene(image_point);
}

void ImageView::setLayerVisible(Layer layer, bool visible) {
  switch (layer) {
    case Layer::kDetections:
      detections_->setVisible(visible);
      break;
    case Layer::kMarkers:
      markers_->setVisible(visible);
      break;
    case Layer::kTrails:
      trails_->setVisible(visible);
      break;
    case Layer::kEpipolar:
      epipolar_->setVisible(visible);
      break;
  }
}

bool ImageView::isLayerVisible(Layer layer) const {
  switch (layer) {
    case Layer::kDetections:
      return detections_->isVisible();
    case Layer::kMarkers:
      return markers_->isVisible();
    case Layer::kTrails:
      return trails_->isVisible();
    case Layer::kEpipolar:
      return epipolar_->isVisible();
  }
  return false;
}

void ImageView::setTrailLength(int frames) { trails_->setTrailLength(frames); }

void ImageView::setShowLabels(bool show) { markers_->setShowLabels(show); }

void ImageView::fitToWindow() {
  fitted_ = true;
  fitInView(QRectF(-0.5, -0.5, image_size_.width(), image_size_.height()), Qt::KeepAspectRatio);
  emitViewChanged();
}

void ImageView::zoomOneToOne() {
  fitted_ = false;
  const QPointF center = mapToScene(viewport()->rect().center());
  setTransform(QTransform());
  centerOn(center);
  emitViewChanged();
}

void ImageView::zoomBy(double factor, const QPoint& viewport_point) {
  const double target = std::clamp(zoom() * factor, kMinZoom, kMaxZoom);
  factor = target / zoom();
  if (factor == 1) return;
  fitted_ = false;
  // Keep the image point under the cursor where it is.
  const QPointF anchor = mapToScene(viewport_point);
  scale(factor, factor);
  const QPointF moved = mapFromScene(anchor);
  const QPointF delta = moved - QPointF(viewport_point);
  horizontalScrollBar()->setValue(horizontalScrollBar()->value() + qRound(delta.x()));
  verticalScrollBar()->setValue(verticalScrollBar()->value() + qRound(delta.y()));
  emitViewChanged();
}

void ImageView::matchView(double zoom, const QPointF& center) {
  QScopedValueRollback<bool> guard(matching_, true);
  fitted_ = false;
  setTransform(QTransform::fromScale(zoom, zoom));
  centerOn(center);
}

void ImageView::emitViewChanged() {
  if (matching_) return;
  emit viewChangedByUser(zoom(), mapToScene(viewport()->rect().center()));
}

void ImageView::scrollContentsBy(int dx, int dy) {
  QGraphicsView::scrollContentsBy(dx, dy);
  if (panning_) emitViewChanged();
}

void ImageView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fitted_) fitToWindow();
}

void ImageView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps != 0) zoomBy(std::pow(1.25, steps), event->position().toPoint());
  event->accept();
}

double ImageView::pickRadius() const { return kPickPixels / std::max(zoom(), 1e-6); }

void ImageView::mousePressEvent(QMouseEvent* event) {
  press_position_ = event->pos();
  last_pan_position_ = event->pos();
  dragged_ = false;
  panning_ = event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton ||
             event->button() == Qt::RightButton;
  event->accept();
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_ && event->buttons() != Qt::NoButton) {
    if ((event->pos() - press_position_).manhattanLength() > QApplication::startDragDistance()) {
      dragged_ = true;
      fitted_ = false;
    }
    if (dragged_) {
      const QPoint delta = event->pos() - last_pan_position_;
      last_pan_position_ = event->pos();
      horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
      verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
      setCursor(Qt::ClosedHandCursor);
    }
  } else {
    updateHover(event->pos());
  }
  event->accept();
}

void ImageView::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragged_ && event->button() == Qt::LeftButton) selectAt(event->pos(), event->modifiers());
  panning_ = false;
  dragged_ = false;
  unsetCursor();
  event->accept();
}

void ImageView::leaveEvent(QEvent* event) {
  if (document_->hover().view == view_) document_->setHover({});
  QGraphicsView::leaveEvent(event);
}

void ImageView::updateHover(const QPoint& viewport_point) {
  const QPointF point = mapToScene(viewport_point);
  HoverTarget hover;
  hover.view = view_;
  const TrackId track = markers_->isVisible() ? markers_->trackAt(point, pickRadius()) : -1;
  if (track >= 0) {
    hover.kind = HoverTarget::Kind::kTrack;
    hover.track = track;
    hover.pixel = *markers_->markerOf(track);
  } else if (detections_->isVisible()) {
    const int index = detections_->detectionAt(point, pickRadius());
    if (index >= 0) {
      const Detection& detection = document_->detectionsAt(view_, document_->currentFrame())[index];
      hover.kind = HoverTarget::Kind::kDetection;
      hover.detection_index = index;
      hover.pixel = QPointF(detection.x, detection.y);
    }
  }
  if (hover.kind == HoverTarget::Kind::kNone) hover = {};
  document_->setHover(hover);
}

void ImageView::selectAt(const QPoint& viewport_point, Qt::KeyboardModifiers modifiers) {
  const QPointF point = mapToScene(viewport_point);
  TrackId id = markers_->isVisible() ? markers_->trackAt(point, pickRadius()) : -1;
  if (id < 0 && detections_->isVisible()) {
    // A detection that belongs to a track selects that track.
    const int index = detections_->detectionAt(point, pickRadius());
    if (index >= 0) {
      const FrameIndex frame = document_->currentFrame();
      for (const Track& track : document_->tracks().tracks()) {
        const TrackPoint* p = track.At(frame);
        if (p && (view_ == View::kLeft ? p->left_index : p->right_index) == index) {
          id = track.id;
          break;
        }
      }
    }
  }
  if (modifiers & Qt::ControlModifier) {
    if (id < 0) return;
    QSet<TrackId> selection = document_->selection();
    if (!selection.remove(id)) selection.insert(id);
    document_->setSelection(selection);
    return;
  }
  document_->setSelection(id >= 0 ? QSet<TrackId>{id} : QSet<TrackId>{});
}

void ImageView::focusOn(const QSet<TrackId>& ids) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (TrackId id : ids) {
    if (const std::optional<QPointF> pixel = markers_->markerOf(id)) {
      x0 = std::min(x0, pixel->x());
      y0 = std::min(y0, pixel->y());
      x1 = std::max(x1, pixel->x());
      y1 = std::max(y1, pixel->y());
    }
  }
  if (x0 > x1) return;  // none of them is in this frame
  const QPointF center((x0 + x1) / 2, (y0 + y1) / 2);
  // Zoom in to at least 2x around the markers, never out.
  // Each view centres on its own marker, so this is not a synced change.
  matchView(std::max(zoom(), 2.0), center);
}

}  // namespace swarmtrack
