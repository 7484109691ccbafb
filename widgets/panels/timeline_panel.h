#pragma once

#include <QWidget>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QScrollArea;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace swarmtrack {

class Document;

// When each selected track is present: one lane per track, bars where it has
// points, a line at the current frame. A click or drag sets the frame. As
// tall as its lanes; the timeline scrolls it when they do not fit.
class TrackLanesWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TrackLanesWidget(Document* document, QWidget* parent = nullptr);

  // Beyond this many selected tracks the last lane says "+N more".
  static constexpr int kMaxLanes = 64;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;
  int laneCount() const;
  // Where lane `lane` (0 = the smallest selected id) is drawn.
  QRect laneRect(int lane) const;
  // The height of `lanes` lanes with the margins.
  static int heightForLanes(int lanes);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  double frameToX(double frame) const;
  int xToFrame(double x) const;

  Document* document_;
};

// The timeline dock: frame slider and spin box, play/pause at a chosen rate,
// and the lanes of the selected tracks. Its actions (step, jump, play) carry
// the keyboard shortcuts; the main window puts them in a menu.
class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TimelinePanel(Document* document, QWidget* parent = nullptr);

  QSlider* slider() const { return slider_; }
  QSpinBox* frameSpinBox() const { return frame_spin_; }
  QDoubleSpinBox* rateSpinBox() const { return rate_spin_; }
  QAction* playAction() const { return play_action_; }
  // Previous/next frame, ten back/forward, first, last; in menu order.
  QList<QAction*> navigationActions() const { return navigation_actions_; }
  TrackLanesWidget* lanes() const { return lanes_; }
  QScrollArea* lanesScrollArea() const { return lanes_scroll_; }
  bool isPlaying() const;

  // The timeline grows to show this many lanes, then scrolls.
  static constexpr int kVisibleLanes = 4;

 public slots:
  void setPlaying(bool playing);
  void stepFrames(int delta);

 private:
  void updateRange(int frame_count);
  void showFrame(int frame);
  void advancePlayback();
  void updateLanesHeight();

  Document* document_;
  QSlider* slider_;
  QSpinBox* frame_spin_;
  QLabel* count_label_;
  QDoubleSpinBox* rate_spin_;
  QToolButton* play_button_;
  QAction* play_action_;
  QList<QAction*> navigation_actions_;
  TrackLanesWidget* lanes_;
  QScrollArea* lanes_scroll_;
  QTimer* play_timer_;
};

}  // namespace swarmtrack
