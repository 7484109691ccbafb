#include "widgets/tasks/background_task.h"

#include "widgets/document/error_text.h"

#include <QMetaObject>
#include <QThread>

#include <exception>

namespace swarmtrack {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {
  qRegisterMetaType<swarmtrack::RunStatus>("swarmtrack::RunStatus");
}

BackgroundTask::~BackgroundTask() {
  cancel();
  wait();
}

bool BackgroundTask::start(Work work) {
  if (running_) return false;
  wait();  // a finished thread may still be winding down
  stop_ = StopToken();
  running_ = true;
  stage_.clear();
  const StopToken stop = stop_;
  thread_ = QThread::create([this, work = std::move(work), stop] {
    RunStatus status = RunStatus::kFailed;
    QString error;
    try {
      status = work([this](const Progress& p) { report(p); }, stop);
    } catch (const std::exception& exception) {
      error = ErrorText(exception);  // translated for the dialog that shows it
    }
    // Queued: the GUI thread sees the result after all earlier progress.
    QMetaObject::invokeMethod(
        this,
        [this, status, error] {
          running_ = false;
          emit finished(status, error);
        },
        Qt::QueuedConnection);
  });
  thread_->start();
  return true;
}

void BackgroundTask::report(const Progress& progress) {
  // Runs in the worker thread: copy the payload, never block on the GUI.
  QMetaObject::invokeMethod(
      this,
      [this, stage = QString::fromStdString(progress.stage), done = progress.done,
       total = progress.total, message = QString::fromStdString(progress.message)] {
        if (stage != stage_) {
          stage_ = stage;
          stage_timer_.start();
        }
        const double seconds = stage_timer_.isValid() ? stage_timer_.elapsed() / 1000.0 : 0;
        const double rate = seconds > 0.05 ? done / seconds : 0;
        const double left = rate > 0 && total > 0 ? (total - done) / rate : -1;
        emit this->progress(stage, done, total, message, rate, left);
      },
      Qt::QueuedConnection);
}

void BackgroundTask::cancel() { stop_.RequestStop(); }

void BackgroundTask::wait() {
  if (!thread_) return;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
}

}  // namespace swarmtrack
