#pragma once

#include "widgets/image_views/image_view.h"

#include <QWidget>

class QSplitter;

namespace swarmtrack {

class Document;

// The left and right image views side by side, always at the Document's
// frame. With synced zoom, zooming or panning one view does the same to the
// other (same zoom, same image point in the centre).
class StereoViewPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StereoViewPanel(Document* document, QWidget* parent = nullptr);

  ImageView* imageView(View view) const { return view == View::kLeft ? left_ : right_; }
  bool syncZoom() const { return sync_zoom_; }

 public slots:
  void setSyncZoom(bool sync);
  void fitToWindow();
  void zoomOneToOne();
  void setLayerVisible(ImageView::Layer layer, bool visible);
  void setTrailLength(int frames);
  void setShowLabels(bool show);

 private:
  void follow(ImageView* source, double zoom, const QPointF& center);

  ImageView* left_;
  ImageView* right_;
  QSplitter* splitter_;
  bool sync_zoom_ = false;
};

}  // namespace swarmtrack
