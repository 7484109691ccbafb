#include "widgets/image_views/image_overlays.h"

#include "core/geometry/epipolar.h"
#include "widgets/document/document.h"
#include "widgets/document/track_style.h"

#include <QGraphicsScene>
#include <QGraphicsView>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

constexpr double kGridCell = 32;
constexpr double kMarkerRadius = 5;
constexpr double kDetectionRadius = 3.5;

QRectF Grown(const QRectF& rect, double margin) {
  return rect.adjusted(-margin, -margin, margin, margin);
}

QPen CosmeticPen(const QColor& color, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(color, width, style);
  pen.setCosmetic(true);
  return pen;
}

}  // namespace

std::optional<QPointF> PointPixel(const Document& document, View view, const TrackPoint& point) {
  const bool left = view == View::kLeft;
  if (left ? point.HasLeft() : point.HasRight()) {
    const Eigen::Vector2d& pixel = left ? point.left : point.right;
    return QPointF(pixel.x(), pixel.y());
  }
  const StereoRig* rig = document.rig();
  if (rig && rig->HasMetric() && point.HasPosition()) {
    const Camera& camera = CameraOf(*rig, view);
    if (!camera.IsInFront(point.position)) return std::nullopt;
    const Eigen::Vector2d pixel = camera.Project(point.position);
    return QPointF(pixel.x(), pixel.y());
  }
  return std::nullopt;
}

void RingSprites::Draw(QPainter* painter, const QPointF& center, const QColor& color, double radius,
                       double width) {
  const double dpr = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
  const auto quantized = [](double value, double steps) {
    return static_cast<quint64>(std::clamp(std::lround(value * steps), 0L, 255L));
  };
  const quint64 key = (static_cast<quint64>(color.rgba()) << 32) | (quantized(radius, 8) << 24) |
                      (quantized(width, 16) << 16) | (quantized(dpr, 32) << 8);
  auto it = sprites_.find(key);
  if (it == sprites_.end()) {
    // Colours are few in practice; a bound keeps a pathological session small.
    if (sprites_.size() > 4096) sprites_.clear();
    const double side = std::ceil(2 * radius + width + 2);
    QPixmap sprite(static_cast<int>(std::ceil(side * dpr)),
                   static_cast<int>(std::ceil(side * dpr)));
    sprite.setDevicePixelRatio(dpr);
    sprite.fill(Qt::transparent);
    QPainter sprite_painter(&sprite);
    sprite_painter.setRenderHint(QPainter::Antialiasing, true);
    sprite_painter.setPen(QPen(color, width));
    sprite_painter.setBrush(Qt::NoBrush);
    sprite_painter.drawEllipse(QPointF(side / 2, side / 2), radius, radius);
    sprite_painter.end();
    it = sprites_.insert(key, sprite);
  }
  const double half = it->width() / dpr / 2;
  painter->drawPixmap(QPointF(std::round(center.x() - half), std::round(center.y() - half)), *it);
}

OverlayLayer::OverlayLayer(Document* document, View view) : document_(document), view_(view) {
  setFlag(QGraphicsItem::ItemUsesExtendedStyleOption);
  setAcceptedMouseButtons(Qt::NoButton);
}

void OverlayLayer::repaintViews() {
  if (QGraphicsScene* owner = scene()) {
    for (QGraphicsView* view : owner->views()) view->viewport()->update();
  }
}

void OverlayLayer::setImageRect(const QRectF& rect) {
  prepareGeometryChange();
  image_rect_ = rect;
  rebuild();
}

// --- detections ------------------------------------------------------------------

void DetectionLayer::rebuild() {
  positions_.clear();
  merged_.clear();
  grid_.Reset(image_rect_, kGridCell);
  const auto& detections = document_->detectionsAt(view_, document_->currentFrame());
  positions_.reserve(detections.size());
  for (size_t i = 0; i < detections.size(); ++i) {
    positions_.emplace_back(detections[i].x, detections[i].y);
    merged_.push_back(detections[i].merged);
    grid_.Insert(positions_.back(), static_cast<int>(i));
  }
  repaintViews();
}

int DetectionLayer::detectionAt(const QPointF& point, double radius) const {
  return grid_.Nearest(point, radius);
}

void DetectionLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const QTransform transform = painter->worldTransform();
  const double scale = std::sqrt(std::abs(transform.determinant()));
  const QRectF exposed = Grown(option->exposedRect, 2 * kDetectionRadius / std::max(scale, 1e-6));
  painter->save();
  painter->resetTransform();
  painter->setRenderHint(QPainter::Antialiasing, true);
  painter->setBrush(Qt::NoBrush);
  const QColor normal(90, 255, 120, 210);
  const QColor merged(255, 150, 40, 230);
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (!exposed.contains(positions_[i])) continue;
    rings_.Draw(painter, transform.map(positions_[i]), merged_[i] ? merged : normal,
                kDetectionRadius, 1.2);
  }
  const HoverTarget& hover = document_->hover();
  if (hover.kind == HoverTarget::Kind::kDetection && hover.view == view_ &&
      hover.detection_index >= 0 && hover.detection_index < static_cast<int>(positions_.size())) {
    painter->setPen(QPen(HoverColor(), 2));
    painter->drawEllipse(transform.map(positions_[hover.detection_index]), 2 * kDetectionRadius,
                         2 * kDetectionRadius);
  }
  painter->restore();
}

// --- markers ------------------------------------------------------------------------

void MarkerLayer::rebuild() {
  markers_.clear();
  grid_.Reset(image_rect_, kGridCell);
  const FrameIndex frame = document_->currentFrame();
  for (const Track& track : document_->tracks().tracks()) {
    const TrackPoint* point = track.At(frame);
    if (!point) continue;
    const std::optional<QPointF> pixel = PointPixel(*document_, view_, *point);
    if (!pixel) continue;
    grid_.Insert(*pixel, static_cast<int>(markers_.size()));
    markers_.push_back({track.id, *pixel, TrackColor(track.id), point->HasFlag(kFlagVerified)});
    if (!labels_.contains(track.id)) {
      QStaticText label(QString::number(track.id));
      label.setPerformanceHint(QStaticText::AggressiveCaching);
      labels_.insert(track.id, label);
    }
  }
  repaintViews();
}

void MarkerLayer::setShowLabels(bool show) {
  show_labels_ = show;
  repaintViews();
}

TrackId MarkerLayer::trackAt(const QPointF& point, double radius) const {
  const int index = grid_.Nearest(point, radius);
  return index >= 0 ? markers_[index].id : -1;
}

int MarkerLayer::verifiedCount() const {
  return static_cast<int>(std::count_if(markers_.begin(), markers_.end(),
                                        [](const Marker& marker) { return marker.verified; }));
}

std::optional<QPointF> MarkerLayer::markerOf(TrackId id) const {
  for (const Marker& marker : markers_) {
    if (marker.id == id) return marker.pixel;
  }
  return std::nullopt;
}

void MarkerLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const QTransform transform = painter->worldTransform();
  const double scale = std::sqrt(std::abs(transform.determinant()));
  const QRectF exposed = Grown(option->exposedRect, 40 / std::max(scale, 1e-6));
  const HoverTarget& hover = document_->hover();
  const TrackId hovered = hover.kind == HoverTarget::Kind::kTrack ? hover.track : -1;
  painter->save();
  painter->resetTransform();
  painter->setRenderHint(QPainter::Antialiasing, true);
  painter->setBrush(Qt::NoBrush);
  const QPen selected_pen(SelectionColor(), 2.5);
  const QPen hover_pen(HoverColor(), 2);
  const QPen label_shadow(QColor(0, 0, 0, 200));
  QPen tick_pen(VerifiedColor(), 2.2);
  tick_pen.setCapStyle(Qt::RoundCap);
  tick_pen.setJoinStyle(Qt::RoundJoin);
  QPen tick_shadow = tick_pen;
  tick_shadow.setColor(QColor(0, 0, 0, 200));
  tick_shadow.setWidthF(4);
  for (const Marker& marker : markers_) {
    if (!exposed.contains(marker.pixel)) continue;
    const QPointF center = transform.map(marker.pixel);
    const bool selected = document_->isSelected(marker.id);
    rings_.Draw(painter, center, marker.color, kMarkerRadius, 2);
    if (marker.verified) {
      // A check mark, the table's sign for verified, dark-edged to read on any image.
      const QPointF tick[] = {center + QPointF(kMarkerRadius + 1, kMarkerRadius + 1),
                              center + QPointF(kMarkerRadius + 4, kMarkerRadius + 4),
                              center + QPointF(kMarkerRadius + 10, kMarkerRadius - 3)};
      painter->setPen(tick_shadow);
      painter->drawPolyline(tick, 3);
      painter->setPen(tick_pen);
      painter->drawPolyline(tick, 3);
    }
    if (selected) {
      painter->setPen(selected_pen);
      painter->drawEllipse(center, kMarkerRadius + 3, kMarkerRadius + 3);
    }
    if (marker.id == hovered) {
      painter->setPen(hover_pen);
      painter->drawEllipse(center, kMarkerRadius + 6, kMarkerRadius + 6);
    }
    if (show_labels_) {
      const QPointF at = center + QPointF(kMarkerRadius + 2, -kMarkerRadius - 14);
      const QStaticText& label = labels_[marker.id];
      painter->setPen(label_shadow);
      painter->drawStaticText(at + QPointF(1, 1), label);
      painter->setPen(selected ? SelectionColor() : marker.color);
      painter->drawStaticText(at, label);
    }
  }
  painter->restore();
}

// --- trails -------------------------------------------------------------------------

void TrailLayer::setTrailLength(int frames) {
  trail_length_ = std::max(1, frames);
  rebuild();
}

void TrailLayer::rebuild() {
  trails_.clear();
  const FrameIndex frame = document_->currentFrame();
  const FrameIndex first = frame - trail_length_;
  for (const Track& track : document_->tracks().tracks()) {
    if (track.empty() || track.LastFrame() < first || track.FirstFrame() > frame) continue;
    const auto begin =
        std::lower_bound(track.points.begin(), track.points.end(), first,
                         [](const TrackPoint& point, FrameIndex f) { return point.frame < f; });
    QPolygonF points;
    for (auto it = begin; it != track.points.end() && it->frame <= frame; ++it) {
      if (const std::optional<QPointF> pixel = PointPixel(*document_, view_, *it)) {
        points << *pixel;
      }
    }
    if (points.size() >= 2) trails_.push_back({track.id, std::move(points), TrackColor(track.id)});
  }
  repaintViews();
}

void TrailLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const QRectF exposed = option->exposedRect;
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing, true);
  painter->setBrush(Qt::NoBrush);
  for (int pass = 0; pass < 2; ++pass) {
    // Selected trails last, so they sit on top.
    for (const Trail& trail : trails_) {
      const bool selected = document_->isSelected(trail.id);
      if (selected != (pass == 1)) continue;
      if (!exposed.intersects(trail.points.boundingRect())) continue;
      QColor color = selected ? SelectionColor() : trail.color;
      if (!selected) color.setAlpha(190);
      // 1 px takes the raster engine's fast path for antialiased lines.
      painter->setPen(CosmeticPen(color, selected ? 2.5 : 1.0));
      painter->drawPolyline(trail.points);
    }
  }
  painter->restore();
}

// --- epipolar curve --------------------------------------------------------------------

void EpipolarLayer::rebuild() {
  curve_.clear();
  band_.clear();
  const HoverTarget& hover = document_->hover();
  const StereoRig* rig = document_->rig();
  std::optional<std::pair<View, QPointF>> source = pinned_;
  if (!source && hover.kind != HoverTarget::Kind::kNone) source = {hover.view, hover.pixel};
  if (source && source->first != view_ && rig) {
    const std::vector<Eigen::Vector2d> samples = EpipolarCurve(
        *rig, source->first, Eigen::Vector2d(source->second.x(), source->second.y()), 2.0);
    for (const Eigen::Vector2d& sample : samples) curve_ << QPointF(sample.x(), sample.y());
    // The band: the curve offset by +-eps_e along its local normal.
    const double eps = document_->epipolarTolerance();
    QPolygonF upper, lower;
    for (int i = 0; i < curve_.size(); ++i) {
      const QPointF a = curve_[std::max(0, i - 1)];
      const QPointF b = curve_[std::min(static_cast<int>(curve_.size()) - 1, i + 1)];
      QPointF tangent = b - a;
      const double length = std::hypot(tangent.x(), tangent.y());
      if (length <= 0) continue;
      const QPointF normal(-tangent.y() / length, tangent.x() / length);
      upper << curve_[i] + eps * normal;
      lower.prepend(curve_[i] - eps * normal);
    }
    band_ = upper + lower;
  }
  repaintViews();
}

void EpipolarLayer::pin(View source, const QPointF& pixel) {
  pinned_ = std::make_pair(source, pixel);
  rebuild();
}

void EpipolarLayer::unpin() {
  if (!pinned_) return;
  pinned_.reset();
  rebuild();
}

void EpipolarLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  if (curve_.size() < 2) return;
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing, true);
  QColor fill = HoverColor();
  fill.setAlpha(45);
  painter->setPen(CosmeticPen(
      QColor(HoverColor().red(), HoverColor().green(), HoverColor().blue(), 140), 1, Qt::DashLine));
  painter->setBrush(fill);
  painter->drawPolygon(band_);
  painter->setBrush(Qt::NoBrush);
  painter->setPen(CosmeticPen(HoverColor(), 1.5));
  painter->drawPolyline(curve_);
  painter->restore();
}

}  // namespace swarmtrack
