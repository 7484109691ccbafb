#pragma once

#include <QEventLoop>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QProgressBar;
class QStatusBar;
class QToolButton;
class QWidget;

namespace swarmtrack {

// Reads a file (a project, a rig, tracks, ground truth) off the GUI thread,
// so that no file can freeze the window: a file on a stalled network share,
// a pipe, or one that a reader takes long over. The read runs on a detached
// worker thread; when it returns, its result is applied on the GUI thread.
// Cancel drops the result at once: the worker is not interrupted (readers
// take no stop token) but whatever it returns is thrown away, so the open
// project stays exactly as it was. A worker still blocked when the
// application quits does not keep it from quitting (see
// FileReadTask::AnyReadStillRunning). One read at a time: a new one cancels
// the one before.
class FileReadTask : public QObject {
  Q_OBJECT

 public:
  // The status bar gets a busy bar, "Reading <name>..." and a Cancel button
  // (object names "FileReadProgress", "FileReadCancel"), shown while a read runs.
  explicit FileReadTask(QStatusBar* status_bar, QObject* parent = nullptr);
  ~FileReadTask() override;

  // Runs `read` on a worker. It returns the function that applies its result
  // (called on the GUI thread unless cancelled) or throws: then `failed` is
  // called on the GUI thread with the error's text. `what` names the file
  // for the status bar ("project.swarmproj").
  using Apply = std::function<void()>;
  void start(const QString& what, std::function<Apply()> read,
             std::function<void(const QString& error)> failed);

  // Runs `read` on a worker and waits for it while the GUI thread goes on
  // processing events (the window repaints, Cancel works, the application
  // can quit). Returns the result; nullopt when the read threw (`error` gets
  // its text) or was cancelled (`error` stays empty), by Cancel, by another
  // read, or by the application quitting.
  template <typename T>
  std::optional<T> read(const QString& what, std::function<T()> reader, QString* error);

  bool isRunning() const { return running_; }
  // What runs, for tests and the status bar ("" when idle).
  QString runningWhat() const { return running_ ? what_ : QString(); }
  QWidget* progressWidget() const { return widget_; }

  // True while a worker of any FileReadTask has not returned yet (it may be
  // cancelled and blocked in a read); the application then ends without
  // running static destructors, which the worker might still use.
  static bool AnyReadStillRunning();

 public slots:
  // Drops the running read's result; finished(false) follows at once.
  void cancel();

 signals:
  void started(const QString& what);
  // applied: the result was applied (false: cancelled or failed).
  void finished(bool applied);

 private:
  struct Shared;
  void deliver(int generation, Apply apply, const QString& error, bool ok);
  void showProgress(bool visible);

  std::shared_ptr<Shared> shared_;
  int generation_ = 0;
  bool running_ = false;
  QString what_;
  std::function<void(const QString&)> failed_;
  QWidget* widget_ = nullptr;
  QLabel* label_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QToolButton* cancel_ = nullptr;
};

template <typename T>
std::optional<T> FileReadTask::read(const QString& what, std::function<T()> reader,
                                    QString* error) {
  // The worker may outlive this call (cancelled while blocked): it shares the
  // result slot instead of writing into this frame.
  auto result = std::make_shared<std::optional<T>>();
  auto failure = std::make_shared<QString>();
  QEventLoop loop;
  bool done = false;
  start(
      what,
      [result, reader = std::move(reader)]() -> Apply {
        auto value = std::make_shared<T>(reader());
        return [result, value] { *result = std::move(*value); };
      },
      [failure](const QString& text) { *failure = text; });
  // Connected after start(): starting cancels a read still running, whose
  // finished() is not this one's. The result arrives through the loop.
  const QMetaObject::Connection connection = connect(this, &FileReadTask::finished, &loop, [&] {
    done = true;
    loop.quit();
  });
  loop.exec();
  disconnect(connection);
  if (!done) cancel();  // the loop ended without the read: the application quits
  if (error) *error = *failure;
  return std::move(*result);
}

}  // namespace swarmtrack
