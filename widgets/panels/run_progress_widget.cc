#include "widgets/panels/run_progress_widget.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <QToolButton>

#include <cmath>

namespace swarmtrack {
namespace {

constexpr int kShowIntervalMs = 500;

QString FormatSeconds(double seconds) {
  const int s = static_cast<int>(std::ceil(seconds));
  if (s < 60) return RunProgressWidget::tr("%1 s left").arg(s);
  return RunProgressWidget::tr("%1 min %2 s left").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

}  // namespace

RunProgressWidget::RunProgressWidget(QAction* cancel, QWidget* parent) : QWidget(parent) {
  setObjectName("RunProgress");
  label_ = new QLabel(this);
  label_->setObjectName("RunProgressLabel");
  bar_ = new QProgressBar(this);
  bar_->setObjectName("RunProgressBar");
  bar_->setFixedWidth(160);
  bar_->setTextVisible(true);
  cancel_ = new QToolButton(this);
  cancel_->setDefaultAction(cancel);
  cancel_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  // Fixed sizes: a report never changes the status bar's layout.
  label_->setFixedWidth(label_->fontMetrics().horizontalAdvance(
      tr("Reconstructing: frame 0000 of 0000, 00.0 frames/s, 00 min 00 s left")));
  pending_timer_ = new QTimer(this);
  pending_timer_->setSingleShot(true);
  connect(pending_timer_, &QTimer::timeout, this, [this] { display(pending_); });
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  // Showing it then changes no layout either.
  QSizePolicy policy = sizePolicy();
  policy.setRetainSizeWhenHidden(true);
  setSizePolicy(policy);
  hide();
}

QString RunProgressWidget::stageName(const QString& stage) {
  if (stage == "background") return tr("Estimating the background");
  if (stage == "detect") return tr("Detecting blobs");
  if (stage == "reconstruct") return tr("Reconstructing");
  if (stage == "write") return tr("Writing");
  if (stage == "render") return tr("Rendering");
  return stage;
}

void RunProgressWidget::begin(const QString& title) {
  title_ = title;
  label_->setText(tr("%1: starting...").arg(title));
  shown_stage_.clear();
  shown_.invalidate();
  bar_->setRange(0, 0);  // busy until the first report
  show();
}

void RunProgressWidget::report(const QString& stage, qint64 done, qint64 total,
                               const QString& message, double rate, double seconds_left) {
  pending_ = {stage, done, total, message, rate, seconds_left};
  const bool stage_changed = shown_stage_ != stage;
  if (stage_changed || !shown_.isValid() || shown_.elapsed() >= kShowIntervalMs) {
    display(pending_);
  } else if (!pending_timer_->isActive()) {
    pending_timer_->start(kShowIntervalMs - static_cast<int>(shown_.elapsed()));
  }
}

void RunProgressWidget::display(const Report& report) {
  pending_timer_->stop();
  shown_.start();
  shown_stage_ = report.stage;
  QString text = stageName(report.stage);
  if (report.total > 0) {
    text += tr(": frame %1 of %2").arg(report.done).arg(report.total);
    bar_->setRange(0, static_cast<int>(report.total));
    bar_->setValue(static_cast<int>(report.done));
  } else {
    bar_->setRange(0, 0);
  }
  if (report.rate > 0) {
    text += tr(", %1 frames/s").arg(report.rate, 0, 'f', report.rate < 10 ? 1 : 0);
  }
  if (report.seconds_left >= 0) text += ", " + FormatSeconds(report.seconds_left);
  label_->setText(text);
  label_->setToolTip(report.message);
}

void RunProgressWidget::end() {
  pending_timer_->stop();
  shown_.invalidate();
  shown_stage_.clear();
  hide();
  bar_->setRange(0, 1);
  bar_->reset();
}

QString RunProgressWidget::text() const { return label_->text(); }

}  // namespace swarmtrack
