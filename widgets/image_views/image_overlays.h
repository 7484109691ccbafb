#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"
#include "widgets/image_views/point_grid.h"

#include <QColor>
#include <QGraphicsItem>
#include <QHash>
#include <QPixmap>
#include <QPolygonF>
#include <QStaticText>

#include <optional>
#include <utility>
#include <vector>

namespace swarmtrack {

class Document;

// Where a track point appears in one camera: its recorded image position,
// else the projection of its 3D position through the rig; nullopt if neither.
std::optional<QPointF> PointPixel(const Document& document, View view, const TrackPoint& point);

// Antialiased rings, drawn once per colour and size and then copied: stroking
// every circle of every frame was a large part of a frame step.
class RingSprites {
 public:
  // A ring of `radius` drawn with a pen `width` wide, centred at `center`;
  // sizes and position in the painter's untransformed (device) coordinates.
  void Draw(QPainter* painter, const QPointF& center, const QColor& color, double radius,
            double width);

 private:
  QHash<quint64, QPixmap> sprites_;
};

// Base of the image views' overlay layers. Each layer is ONE item that draws
// all of its marks, so the scene holds a handful of items, not thousands.
// Marks keep a fixed size on screen: painting happens in device coordinates.
class OverlayLayer : public QGraphicsItem {
 public:
  OverlayLayer(Document* document, View view);

  QRectF boundingRect() const override { return image_rect_; }
  void setImageRect(const QRectF& rect);
  // Recomputes the layer's marks from the document, then repaints.
  virtual void rebuild() = 0;

 protected:
  // Repaints the views of the layer's scene. Not QGraphicsItem::update(): the
  // scene collects that in a queued call that then repaints the window on its
  // own, so a frame step would compose the window once per view.
  void repaintViews();

  Document* document_;
  View view_;
  QRectF image_rect_;
};

// The current frame's detections as small circles.
class DetectionLayer : public OverlayLayer {
 public:
  using OverlayLayer::OverlayLayer;

  void rebuild() override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  // Index of the detection nearest to a scene point within `radius`, or -1.
  int detectionAt(const QPointF& point, double radius) const;
  int count() const { return static_cast<int>(positions_.size()); }

 private:
  std::vector<QPointF> positions_;
  std::vector<bool> merged_;
  PointGrid grid_;
  RingSprites rings_;
};

// The current frame's tracks as coloured markers with their ids; a verified
// point's marker carries a green check mark below and right of its ring.
class MarkerLayer : public OverlayLayer {
 public:
  using OverlayLayer::OverlayLayer;

  void rebuild() override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  void setShowLabels(bool show);
  // The track whose marker is nearest to a scene point within `radius`, or -1.
  TrackId trackAt(const QPointF& point, double radius) const;
  // The marker of a track in this frame, if it has one.
  std::optional<QPointF> markerOf(TrackId id) const;
  int count() const { return static_cast<int>(markers_.size()); }
  // Markers of points a person verified: they carry a check mark.
  int verifiedCount() const;

 private:
  struct Marker {
    TrackId id;
    QPointF pixel;
    QColor color;
    bool verified;  // this frame's point is flagged verified
  };
  std::vector<Marker> markers_;
  QHash<TrackId, QStaticText> labels_;
  PointGrid grid_;
  RingSprites rings_;
  bool show_labels_ = true;
};

// Each track's path over the last n frames, ending at the current frame.
class TrailLayer : public OverlayLayer {
 public:
  using OverlayLayer::OverlayLayer;

  void rebuild() override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  void setTrailLength(int frames);
  int trailLength() const { return trail_length_; }
  int count() const { return static_cast<int>(trails_.size()); }

 private:
  struct Trail {
    TrackId id;
    QPolygonF points;
    QColor color;
  };
  std::vector<Trail> trails_;
  int trail_length_ = 10;
};

// The epipolar curve (lens distortion applied) of the item hovered in the
// OTHER view, with the band of half-width eps_e around it. A pinned point
// (the first click of adding a point by hand) takes the hover's place.
class EpipolarLayer : public OverlayLayer {
 public:
  using OverlayLayer::OverlayLayer;

  void rebuild() override;
  // Draws the curve of `pixel` in the other view `source` until unpinned.
  void pin(View source, const QPointF& pixel);
  void unpin();
  bool isPinned() const { return pinned_.has_value(); }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  // In distorted pixels of this view; empty when nothing is hovered there.
  const QPolygonF& curve() const { return curve_; }

 private:
  QPolygonF curve_;
  QPolygonF band_;  // closed outline: one side forward, the other back
  std::optional<std::pair<View, QPointF>> pinned_;
};

}  // namespace swarmtrack
