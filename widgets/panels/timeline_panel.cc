#include "widgets/panels/timeline_panel.h"

#include "widgets/document/document.h"
#include "widgets/document/track_style.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {
constexpr int kLaneHeight = 12;
constexpr int kLaneGap = 3;
constexpr int kLaneMargin = 6;

// As tall as the lanes it is asked to show (its minimum height), no taller,
// so the timeline dock takes no more room than the selection needs.
class LanesScrollArea : public QScrollArea {
 public:
  using QScrollArea::QScrollArea;
  QSize sizeHint() const override { return {QScrollArea::sizeHint().width(), minimumHeight()}; }
};
}  // namespace

TrackLanesWidget::TrackLanesWidget(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setObjectName("TrackLanes");
  setMouseTracking(false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  connect(document_, &Document::selectionChanged, this, [this] {
    updateGeometry();
    update();
  });
  connect(document_, &Document::tracksChanged, this, qOverload<>(&QWidget::update));
  connect(document_, &Document::tracksEdited, this, qOverload<>(&QWidget::update));
  connect(document_, &Document::currentFrameChanged, this, qOverload<>(&QWidget::update));
  connect(document_, &Document::frameCountChanged, this, qOverload<>(&QWidget::update));
}

int TrackLanesWidget::laneCount() const {
  return std::min(static_cast<int>(document_->selection().size()), kMaxLanes);
}

int TrackLanesWidget::heightForLanes(int lanes) {
  lanes = std::max(1, lanes);
  return 2 * kLaneMargin + lanes * kLaneHeight + (lanes - 1) * kLaneGap;
}

QRect TrackLanesWidget::laneRect(int lane) const {
  return {0, kLaneMargin + lane * (kLaneHeight + kLaneGap), width(), kLaneHeight};
}

QSize TrackLanesWidget::sizeHint() const { return {400, heightForLanes(laneCount())}; }

// Every lane: in the scroll area the widget is never squeezed below them.
QSize TrackLanesWidget::minimumSizeHint() const { return {100, heightForLanes(laneCount())}; }

double TrackLanesWidget::frameToX(double frame) const {
  const int count = document_->frameCount();
  const double left = kLaneMargin + 60;
  const double width = std::max(1, this->width() - kLaneMargin - 60 - kLaneMargin);
  return left + width * (frame + 0.5) / std::max(1, count);
}

int TrackLanesWidget::xToFrame(double x) const {
  const int count = document_->frameCount();
  const double left = kLaneMargin + 60;
  const double width = std::max(1, this->width() - kLaneMargin - 60 - kLaneMargin);
  return std::clamp(static_cast<int>(std::floor((x - left) / width * count)), 0, count - 1);
}

void TrackLanesWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  QList<TrackId> ids(document_->selection().begin(), document_->selection().end());
  std::sort(ids.begin(), ids.end());
  painter.setPen(palette().color(QPalette::PlaceholderText));
  if (ids.isEmpty()) {
    painter.drawText(rect().adjusted(kLaneMargin, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft,
                     tr("Select tracks to see when they are present"));
  }
  const int lanes = laneCount();
  for (int lane = 0; lane < lanes; ++lane) {
    const Track* track = document_->tracks().Find(ids[lane]);
    if (!track) continue;
    const int y = kLaneMargin + lane * (kLaneHeight + kLaneGap);
    QString name = lane == kMaxLanes - 1 && ids.size() > kMaxLanes
                       ? tr("+%1 more").arg(ids.size() - kMaxLanes + 1)
                       : QString::number(track->id);
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(QRect(kLaneMargin, y, 56, kLaneHeight), Qt::AlignVCenter | Qt::AlignLeft,
                     name);
    const QColor color = TrackColor(track->id);
    // One bar per run of consecutive frames.
    size_t start = 0;
    for (size_t i = 1; i <= track->points.size(); ++i) {
      if (i < track->points.size() && track->points[i].frame == track->points[i - 1].frame + 1) {
        continue;
      }
      const double x0 = frameToX(track->points[start].frame - 0.5);
      const double x1 = frameToX(track->points[i - 1].frame + 0.5);
      painter.fillRect(QRectF(x0, y, std::max(1.0, x1 - x0), kLaneHeight), color);
      start = i;
    }
  }
  const double x = frameToX(document_->currentFrame());
  painter.setPen(QPen(SelectionColor().darker(130), 2));
  painter.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void TrackLanesWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    document_->setCurrentFrame(xToFrame(event->position().x()));
  }
}

void TrackLanesWidget::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() & Qt::LeftButton) {
    document_->setCurrentFrame(xToFrame(event->position().x()));
  }
}

TimelinePanel::TimelinePanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("FrameSlider");
  slider_->setFocusPolicy(Qt::ClickFocus);
  frame_spin_ = new QSpinBox(this);
  frame_spin_->setObjectName("FrameSpinBox");
  frame_spin_->setToolTip(tr("Current frame"));
  frame_spin_->setKeyboardTracking(false);
  count_label_ = new QLabel(this);
  rate_spin_ = new QDoubleSpinBox(this);
  rate_spin_->setObjectName("PlaybackRate");
  rate_spin_->setRange(0.5, 120);
  rate_spin_->setValue(25);
  rate_spin_->setSuffix(tr(" fps"));
  rate_spin_->setDecimals(1);
  rate_spin_->setToolTip(tr("Playback rate in frames per second"));

  play_timer_ = new QTimer(this);
  play_timer_->setTimerType(Qt::PreciseTimer);
  connect(play_timer_, &QTimer::timeout, this, &TimelinePanel::advancePlayback);
  connect(rate_spin_, &QDoubleSpinBox::valueChanged, this,
          [this](double rate) { play_timer_->setInterval(static_cast<int>(1000.0 / rate)); });
  play_timer_->setInterval(static_cast<int>(1000.0 / rate_spin_->value()));

  play_action_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("&Play"), this);
  play_action_->setCheckable(true);
  play_action_->setShortcut(QKeySequence(Qt::Key_Space));
  play_action_->setToolTip(tr("Play or pause (Space)"));
  connect(play_action_, &QAction::toggled, this, &TimelinePanel::setPlaying);
  play_button_ = new QToolButton(this);
  play_button_->setObjectName("PlayButton");
  play_button_->setDefaultAction(play_action_);

  auto add_step = [this](const QString& text, const QKeySequence& key, auto handler) {
    auto* action = new QAction(text, this);
    action->setShortcut(key);
    connect(action, &QAction::triggered, this, handler);
    navigation_actions_.append(action);
    return action;
  };
  add_step(tr("Previous Frame"), QKeySequence(Qt::Key_Left), [this] { stepFrames(-1); });
  add_step(tr("Next Frame"), QKeySequence(Qt::Key_Right), [this] { stepFrames(1); });
  add_step(tr("Back Ten Frames"), QKeySequence(Qt::SHIFT | Qt::Key_Left),
           [this] { stepFrames(-10); });
  add_step(tr("Forward Ten Frames"), QKeySequence(Qt::SHIFT | Qt::Key_Right),
           [this] { stepFrames(10); });
  add_step(tr("First Frame"), QKeySequence(Qt::Key_Home),
           [this] { document_->setCurrentFrame(0); });
  add_step(tr("Last Frame"), QKeySequence(Qt::Key_End),
           [this] { document_->setCurrentFrame(document_->frameCount() - 1); });

  lanes_ = new TrackLanesWidget(document_, this);
  lanes_scroll_ = new LanesScrollArea(this);
  lanes_scroll_->setObjectName("TrackLanesScroll");
  lanes_scroll_->setWidget(lanes_);
  lanes_scroll_->setWidgetResizable(true);
  lanes_scroll_->setFrameShape(QFrame::NoFrame);
  lanes_scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  lanes_scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);

  auto* controls = new QHBoxLayout;
  controls->addWidget(play_button_);
  controls->addWidget(rate_spin_);
  controls->addWidget(slider_, 1);
  controls->addWidget(frame_spin_);
  controls->addWidget(count_label_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  layout->addLayout(controls);
  layout->addWidget(lanes_scroll_, 1);
  connect(document_, &Document::selectionChanged, this, &TimelinePanel::updateLanesHeight);
  updateLanesHeight();

  connect(slider_, &QSlider::valueChanged, document_, &Document::setCurrentFrame);
  connect(frame_spin_, &QSpinBox::valueChanged, document_, &Document::setCurrentFrame);
  connect(document_, &Document::currentFrameChanged, this, &TimelinePanel::showFrame);
  connect(document_, &Document::frameCountChanged, this, &TimelinePanel::updateRange);
  updateRange(document_->frameCount());
  showFrame(document_->currentFrame());
}

void TimelinePanel::updateRange(int frame_count) {
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_spin(frame_spin_);
  slider_->setRange(0, frame_count - 1);
  slider_->setPageStep(10);
  frame_spin_->setRange(0, frame_count - 1);
  count_label_->setText(tr("/ %1").arg(frame_count - 1));
  showFrame(document_->currentFrame());
}

void TimelinePanel::showFrame(int frame) {
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_spin(frame_spin_);
  slider_->setValue(frame);
  frame_spin_->setValue(frame);
}

void TimelinePanel::updateLanesHeight() {
  // Room for each selected track up to kVisibleLanes (the dock grows with
  // it), a scroll bar beyond; a user may still make the dock taller.
  const int lanes = std::min(lanes_->laneCount(), kVisibleLanes);
  lanes_scroll_->setMinimumHeight(TrackLanesWidget::heightForLanes(lanes));
}

bool TimelinePanel::isPlaying() const { return play_timer_->isActive(); }

void TimelinePanel::setPlaying(bool playing) {
  if (playing && document_->currentFrame() >= document_->frameCount() - 1) {
    document_->setCurrentFrame(0);  // replay from the start
  }
  if (playing) {
    play_timer_->start();
  } else {
    play_timer_->stop();
  }
  const QSignalBlocker block(play_action_);
  play_action_->setChecked(playing);
  play_action_->setText(playing ? tr("&Pause") : tr("&Play"));
  play_action_->setIcon(
      style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void TimelinePanel::stepFrames(int delta) {
  document_->setCurrentFrame(document_->currentFrame() + delta);
}

void TimelinePanel::advancePlayback() {
  if (document_->currentFrame() >= document_->frameCount() - 1) {
    setPlaying(false);
    return;
  }
  stepFrames(1);
}

}  // namespace swarmtrack
