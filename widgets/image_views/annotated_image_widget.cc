#include "widgets/image_views/annotated_image_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

namespace swarmtrack {

AnnotatedImageWidget::AnnotatedImageWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void AnnotatedImageWidget::setImage(const QImage& image) {
  image_ = image;
  update();
}

void AnnotatedImageWidget::setOrderedPoints(const QVector<QPointF>& points) {
  ordered_points_ = points;
  update();
}

void AnnotatedImageWidget::setMarkers(const QVector<Marker>& markers) {
  markers_ = markers;
  update();
}

void AnnotatedImageWidget::setPlaceholderText(const QString& text) {
  placeholder_ = text;
  update();
}

void AnnotatedImageWidget::setPickingEnabled(bool enabled) {
  picking_ = enabled;
  setCursor(enabled ? Qt::CrossCursor : Qt::ArrowCursor);
}

QRectF AnnotatedImageWidget::imageRect() const {
  if (image_.isNull()) return {};
  const QSizeF size = QSizeF(image_.size()).scaled(QSizeF(this->size()), Qt::KeepAspectRatio);
  return QRectF(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
}

QPointF AnnotatedImageWidget::toImage(const QPointF& widget_position) const {
  const QRectF rect = imageRect();
  if (rect.isEmpty()) return {};
  const double scale = rect.width() / image_.width();
  return (widget_position - rect.topLeft()) / scale - QPointF(0.5, 0.5);
}

QPointF AnnotatedImageWidget::toWidget(const QPointF& image_position) const {
  const QRectF rect = imageRect();
  if (rect.isEmpty()) return {};
  const double scale = rect.width() / image_.width();
  return rect.topLeft() + (image_position + QPointF(0.5, 0.5)) * scale;
}

void AnnotatedImageWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Dark));
  if (image_.isNull()) {
    painter.setPen(palette().color(QPalette::BrightText));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
    return;
  }
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(imageRect(), image_);
  painter.setRenderHint(QPainter::Antialiasing);
  const int count = static_cast<int>(ordered_points_.size());
  for (int i = 0; i + 1 < count; ++i) {
    // Red at the first corner to blue at the last, as OpenCV draws a board.
    const QColor color = QColor::fromHsvF(0.67 * i / std::max(1, count - 1), 0.9, 1.0);
    painter.setPen(QPen(color, 1.5));
    painter.drawLine(toWidget(ordered_points_[i]), toWidget(ordered_points_[i + 1]));
  }
  for (int i = 0; i < count; ++i) {
    const QColor color = QColor::fromHsvF(0.67 * i / std::max(1, count - 1), 0.9, 1.0);
    painter.setPen(QPen(color, i == 0 ? 2.5 : 1.2));
    painter.setBrush(Qt::NoBrush);
    const double radius = i == 0 ? 6 : 3;
    painter.drawEllipse(toWidget(ordered_points_[i]), radius, radius);
  }
  for (const Marker& marker : markers_) {
    const QPointF at = toWidget(marker.position);
    painter.setPen(QPen(marker.color, 2));
    painter.drawLine(at - QPointF(7, 0), at + QPointF(7, 0));
    painter.drawLine(at - QPointF(0, 7), at + QPointF(0, 7));
    if (!marker.label.isEmpty()) painter.drawText(at + QPointF(8, -8), marker.label);
  }
}

void AnnotatedImageWidget::mousePressEvent(QMouseEvent* event) {
  if (!picking_ || image_.isNull() || event->button() != Qt::LeftButton) {
    QWidget::mousePressEvent(event);
    return;
  }
  if (!imageRect().contains(event->position())) return;
  emit imageClicked(toImage(event->position()));
}

}  // namespace swarmtrack
