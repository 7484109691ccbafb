#pragma once

#include "core/base/progress.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <functional>

class QThread;

namespace swarmtrack {

// Runs one piece of long work (a controller's Run) in a worker thread.
// Progress reaches the GUI thread over queued, non-blocking signals; Cancel
// sets the stop token and the work ends at its next check. Destruction
// cancels and waits, so the work never outlives what it refers to.
class BackgroundTask : public QObject {
  Q_OBJECT

 public:
  using Work = std::function<RunStatus(const ProgressCallback&, const StopToken&)>;

  explicit BackgroundTask(QObject* parent = nullptr);
  ~BackgroundTask() override;

  // Starts the work; false if a run is still going.
  bool start(Work work);
  bool isRunning() const { return running_; }

 public slots:
  // Asks the work to stop; returns at once. finished() follows.
  void cancel();
  // Blocks until the worker thread has ended.
  void wait();

 signals:
  // rate: units per second in this stage; seconds_left < 0 when unknown.
  void progress(const QString& stage, qint64 done, qint64 total, const QString& message,
                double rate, double seconds_left);
  // error is empty unless the status is kFailed.
  void finished(swarmtrack::RunStatus status, const QString& error);

 private:
  void report(const Progress& progress);

  QThread* thread_ = nullptr;
  StopToken stop_;
  bool running_ = false;
  QString stage_;
  QElapsedTimer stage_timer_;
};

}  // namespace swarmtrack
