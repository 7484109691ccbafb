#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>

namespace swarmtrack {

// An image scaled to fit, with points drawn on top: the calibration wizard's
// board preview (corners joined in their order) and its scale-check picker
// (a click reports the image pixel, in OpenCV's convention: the centre of the
// top-left pixel is (0, 0)).
class AnnotatedImageWidget : public QWidget {
  Q_OBJECT

 public:
  struct Marker {
    QPointF position;  // image pixels
    QColor color;
    QString label;  // drawn beside the marker; may be empty
  };

  explicit AnnotatedImageWidget(QWidget* parent = nullptr);

  void setImage(const QImage& image);
  // A polyline through the points, coloured from the first to the last, with
  // the first point marked: how a board's corner order shows.
  void setOrderedPoints(const QVector<QPointF>& points);
  void setMarkers(const QVector<Marker>& markers);
  // Text shown when there is no image (e.g. "Board not found").
  void setPlaceholderText(const QString& text);
  // When on, clicks emit imageClicked() and the cursor is a cross.
  void setPickingEnabled(bool enabled);

  const QImage& image() const { return image_; }
  const QVector<Marker>& markers() const { return markers_; }
  // Image pixel under a widget position, and back.
  QPointF toImage(const QPointF& widget_position) const;
  QPointF toWidget(const QPointF& image_position) const;

  QSize sizeHint() const override { return {360, 300}; }

 signals:
  void imageClicked(const QPointF& image_position);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QRectF imageRect() const;

  QImage image_;
  QVector<QPointF> ordered_points_;
  QVector<Marker> markers_;
  QString placeholder_;
  bool picking_ = false;
};

}  // namespace swarmtrack
