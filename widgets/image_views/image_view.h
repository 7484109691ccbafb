#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <QGraphicsView>
#include <QPixmap>

class QGraphicsSimpleTextItem;

namespace swarmtrack {

class Document;
class DetectionLayer;
class EpipolarLayer;
class MarkerLayer;
class TrailLayer;

// One camera's image at the Document's current frame, with overlay layers.
// Wheel zooms around the cursor, a drag (any button) pans, a click selects
// the track under the cursor (Ctrl toggles), hovering a marker or detection
// sets the Document's hover so the other view draws its epipolar curve.
class ImageView : public QGraphicsView {
  Q_OBJECT

 public:
  enum class Layer { kDetections, kMarkers, kTrails, kEpipolar };

  ImageView(Document* document, View view, QWidget* parent = nullptr);

  View view() const { return view_; }
  double zoom() const;  // screen pixels per image pixel
  void setLayerVisible(Layer layer, bool visible);
  bool isLayerVisible(Layer layer) const;
  void setTrailLength(int frames);
  void setShowLabels(bool show);

  DetectionLayer* detectionLayer() const { return detections_; }
  MarkerLayer* markerLayer() const { return markers_; }
  TrailLayer* trailLayer() const { return trails_; }
  EpipolarLayer* epipolarLayer() const { return epipolar_; }
  // Scene (image) point to viewport point and back, for tests and tools.
  QPoint viewportPointOf(const QPointF& image_point) const;

 public slots:
  void fitToWindow();
  void zoomOneToOne();
  // Zoom about a viewport point by `factor` (> 1 zooms in).
  void zoomBy(double factor, const QPoint& viewport_point);
  // Copies another view's zoom and centre (synced zoom).
  void matchView(double zoom, const QPointF& center);

 signals:
  // The zoom or the visible centre changed through user interaction.
  void viewChangedByUser(double zoom, const QPointF& center);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void scrollContentsBy(int dx, int dy) override;
  // The frame is the view's background, not a scene item: an item's change
  // goes through the scene's queued processing, which repaints the window
  // on its own (one more composition of the whole window per view and step).
  void drawBackground(QPainter* painter, const QRectF& rect) override;

 private:
  void updateImage();
  void updateSceneRect();
  void updateHover(const QPoint& viewport_point);
  void selectAt(const QPoint& viewport_point, Qt::KeyboardModifiers modifiers);
  void focusOn(const QSet<TrackId>& ids);
  void emitViewChanged();
  double pickRadius() const;  // 9 screen pixels in image pixels

  Document* document_;
  View view_;
  QPixmap frame_;  // the current frame, drawn with pixel centres at integers
  QGraphicsSimpleTextItem* placeholder_;
  DetectionLayer* detections_;
  MarkerLayer* markers_;
  TrailLayer* trails_;
  EpipolarLayer* epipolar_;
  QSize image_size_;
  bool fitted_ = true;  // keep fitting on resize until the user zooms
  bool panning_ = false;
  bool dragged_ = false;
  bool matching_ = false;
  QPoint press_position_;
  QPoint last_pan_position_;
};

}  // namespace swarmtrack
