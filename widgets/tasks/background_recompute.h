#pragma once

#include "widgets/tasks/background_task.h"

#include <QObject>
#include <QString>

#include <functional>

class QTimer;

namespace swarmtrack {

// Keeps one derived result (a review queue, an evaluation) up to date with
// the document without blocking the GUI. schedule() after every change
// restarts a short delay, so a burst of edits costs one run; then prepare()
// takes a snapshot of the data in the GUI thread and returns the work, which
// runs in a worker thread. A change during a run cancels it (its result
// would be stale) and a new run follows once it has stopped; finished() is
// emitted only for runs that started after the last change.
class BackgroundRecompute : public QObject {
  Q_OBJECT

 public:
  // Returns the work for the current data, or an empty function when there
  // is nothing to compute (e.g. invalid options).
  using Prepare = std::function<BackgroundTask::Work()>;

  // The task (a child) cancels and waits for running work on destruction.
  BackgroundRecompute(Prepare prepare, int delay_ms, QObject* parent = nullptr);

  // The data changed: a new result is wanted after the delay.
  void schedule();
  // A new result is wanted now (or as soon as a stale run has stopped).
  void runNow();
  // True while a result is scheduled, waited for or being computed.
  bool isBusy() const;
  // Blocks until no work runs (tests, shutdown).
  void wait();

 signals:
  void started();
  // A fresh run ended; error is empty unless the status is kFailed.
  void finished(swarmtrack::RunStatus status, const QString& error);

 private:
  void start();
  void taskFinished(RunStatus status, const QString& error);

  Prepare prepare_;
  QTimer* timer_;
  BackgroundTask* task_;
  bool stale_ = false;               // the data changed after the running work started
  bool start_when_stopped_ = false;  // a run is due once the stale one has stopped
};

}  // namespace swarmtrack
