#include "widgets/tasks/file_read_task.h"

#include "widgets/document/error_text.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include <atomic>
#include <mutex>
#include <thread>

namespace swarmtrack {
namespace {

std::atomic<int> g_workers_running{0};

}  // namespace

// What a worker needs to reach its task; the task may be gone by the time
// the read returns.
struct FileReadTask::Shared {
  std::mutex mutex;
  FileReadTask* owner = nullptr;  // null once the task is destroyed
};

FileReadTask::FileReadTask(QStatusBar* status_bar, QObject* parent)
    : QObject(parent), shared_(std::make_shared<Shared>()) {
  shared_->owner = this;
  widget_ = new QWidget(status_bar);
  widget_->setObjectName("FileReadProgress");
  auto* layout = new QHBoxLayout(widget_);
  layout->setContentsMargins(0, 0, 0, 0);
  label_ = new QLabel(widget_);
  bar_ = new QProgressBar(widget_);
  bar_->setRange(0, 0);  // busy: readers report no progress
  bar_->setMaximumWidth(120);
  bar_->setTextVisible(false);
  cancel_ = new QToolButton(widget_);
  cancel_->setObjectName("FileReadCancel");
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop waiting for this file; the open project stays as it is"));
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  connect(cancel_, &QToolButton::clicked, this, &FileReadTask::cancel);
  if (status_bar) status_bar->addPermanentWidget(widget_);
  widget_->hide();
}

FileReadTask::~FileReadTask() {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->owner = nullptr;
}

bool FileReadTask::AnyReadStillRunning() { return g_workers_running.load() > 0; }

void FileReadTask::start(const QString& what, std::function<Apply()> read,
                         std::function<void(const QString& error)> failed) {
  if (running_) cancel();
  running_ = true;
  what_ = what;
  failed_ = std::move(failed);
  const int generation = ++generation_;
  label_->setText(tr("Reading %1...").arg(what));
  showProgress(true);
  emit started(what);
  ++g_workers_running;
  std::thread([shared = shared_, generation, read = std::move(read)] {
    Apply apply;
    QString error;
    bool ok = false;
    try {
      apply = read();
      ok = true;
    } catch (const std::exception& e) {
      error = ErrorText(e);
    } catch (...) {
      error = QStringLiteral("unknown error");
    }
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      if (shared->owner) {
        // Queued to the task's (GUI) thread; dropped with the task if it goes first.
        QMetaObject::invokeMethod(
            shared->owner,
            [owner = shared->owner, generation, apply = std::move(apply), error, ok]() mutable {
              owner->deliver(generation, std::move(apply), error, ok);
            },
            Qt::QueuedConnection);
      }
    }
    --g_workers_running;
  }).detach();
}

void FileReadTask::cancel() {
  if (!running_) return;
  ++generation_;  // whatever the worker returns now is dropped
  running_ = false;
  failed_ = nullptr;
  showProgress(false);
  emit finished(false);
}

void FileReadTask::deliver(int generation, Apply apply, const QString& error, bool ok) {
  if (generation != generation_ || !running_) return;  // cancelled or replaced
  running_ = false;
  showProgress(false);
  auto failed = std::move(failed_);
  failed_ = nullptr;
  if (!ok) {
    if (failed) failed(error);
    emit finished(false);
    return;
  }
  if (apply) apply();
  emit finished(true);
}

void FileReadTask::showProgress(bool visible) { widget_->setVisible(visible); }

}  // namespace swarmtrack
