#include "widgets/image_views/stereo_view_panel.h"

#include <QHBoxLayout>
#include <QSplitter>

namespace swarmtrack {

StereoViewPanel::StereoViewPanel(Document* document, QWidget* parent) : QWidget(parent) {
  left_ = new ImageView(document, View::kLeft, this);
  right_ = new ImageView(document, View::kRight, this);
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->addWidget(left_);
  splitter_->addWidget(right_);
  splitter_->setChildrenCollapsible(false);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);
  connect(left_, &ImageView::viewChangedByUser, this,
          [this](double zoom, const QPointF& center) { follow(left_, zoom, center); });
  connect(right_, &ImageView::viewChangedByUser, this,
          [this](double zoom, const QPointF& center) { follow(right_, zoom, center); });
}

void StereoViewPanel::follow(ImageView* source, double zoom, const QPointF& center) {
  if (!sync_zoom_) return;
  (source == left_ ? right_ : left_)->matchView(zoom, center);
}

void StereoViewPanel::setSyncZoom(bool sync) {
  sync_zoom_ = sync;
  if (sync) right_->matchView(left_->zoom(), left_->mapToScene(left_->viewport()->rect().center()));
}

void StereoViewPanel::fitToWindow() {
  left_->fitToWindow();
  right_->fitToWindow();
}

void StereoViewPanel::zoomOneToOne() {
  left_->zoomOneToOne();
  right_->zoomOneToOne();
}

void StereoViewPanel::setLayerVisible(ImageView::Layer layer, bool visible) {
  left_->setLayerVisible(layer, visible);
  right_->setLayerVisible(layer, visible);
}

void StereoViewPanel::setTrailLength(int frames) {
  left_->setTrailLength(frames);
  right_->setTrailLength(frames);
}

void StereoViewPanel::setShowLabels(bool show) {
  left_->setShowLabels(show);
  right_->setShowLabels(show);
}

}  // namespace swarmtrack
