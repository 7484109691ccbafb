#include "widgets/tasks/background_recompute.h"

#include <QTimer>

namespace swarmtrack {

BackgroundRecompute::BackgroundRecompute(Prepare prepare, int delay_ms, QObject* parent)
    : QObject(parent),
      prepare_(std::move(prepare)),
      timer_(new QTimer(this)),
      task_(new BackgroundTask(this)) {
  timer_->setSingleShot(true);
  timer_->setInterval(delay_ms);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (task_->isRunning()) {
      start_when_stopped_ = true;
    } else {
      start();
    }
  });
  connect(task_, &BackgroundTask::finished, this, &BackgroundRecompute::taskFinished);
}

void BackgroundRecompute::schedule() {
  if (task_->isRunning()) {
    stale_ = true;
    task_->cancel();
  }
  timer_->start();
}

void BackgroundRecompute::runNow() {
  timer_->stop();
  if (task_->isRunning()) {
    stale_ = true;
    start_when_stopped_ = true;
    task_->cancel();
  } else {
    start();
  }
}

bool BackgroundRecompute::isBusy() const {
  return timer_->isActive() || task_->isRunning() || start_when_stopped_;
}

void BackgroundRecompute::wait() { task_->wait(); }

void BackgroundRecompute::start() {
  stale_ = false;
  start_when_stopped_ = false;
  BackgroundTask::Work work = prepare_();
  if (!work) return;
  task_->start(std::move(work));
  emit started();
}

void BackgroundRecompute::taskFinished(RunStatus status, const QString& error) {
  if (!stale_) {
    emit finished(status, error);
    return;
  }
  stale_ = false;
  if (start_when_stopped_) start();
}

}  // namespace swarmtrack
