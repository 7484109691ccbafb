#include "widgets/tasks/file_read_task.h"

#include "core/base/error.h"

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QStatusBar>
#include <QThread>
#include <QTimer>
#include <QToolButton>
#include <gtest/gtest.h>

#include <condition_variable>
#include <memory>
#include <mutex>

namespace swarmtrack {
namespace {

// A reader that blocks until released, like a file on a stalled share.
class Gate {
 public:
  void Wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return open_; });
  }
  void Open() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
    }
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
};

// Processes events until `done` or 5 s.
template <typename Done>
bool ProcessUntil(Done done) {
  QElapsedTimer timer;
  timer.start();
  while (!done() && timer.elapsed() < 5000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  return done();
}

TEST(FileReadTask, AppliesTheResultOnTheGuiThread) {
  QMainWindow window;
  FileReadTask task(window.statusBar());
  QThread* applied_on = nullptr;
  int value = 0;
  bool finished_applied = false;
  QObject::connect(&task, &FileReadTask::finished,
                   [&](bool applied) { finished_applied = applied; });
  task.start(
      "a.swarmproj",
      [&]() -> FileReadTask::Apply {
        const int read = 42;  // what a reader returned
        return [&, read] {
          value = read;
          applied_on = QThread::currentThread();
        };
      },
      [](const QString&) { ADD_FAILURE() << "failed"; });
  EXPECT_TRUE(task.isRunning());
  EXPECT_EQ(task.runningWhat(), "a.swarmproj");
  ASSERT_TRUE(ProcessUntil([&] { return value == 42; }));
  EXPECT_EQ(applied_on, QCoreApplication::instance()->thread());
  EXPECT_TRUE(finished_applied);
  EXPECT_FALSE(task.isRunning());
  EXPECT_FALSE(task.progressWidget()->isVisibleTo(&window));
}

TEST(FileReadTask, ErrorsReachTheFailureHandler) {
  QMainWindow window;
  FileReadTask task(window.statusBar());
  QString error;
  task.start(
      "rig.yml",
      []() -> FileReadTask::Apply {
        throw Error(ErrorCode::kParse, "syntax error", ErrorLocation{"rig.yml", 3, ""});
      },
      [&](const QString& text) { error = text; });
  ASSERT_TRUE(ProcessUntil([&] { return !error.isEmpty(); }));
  EXPECT_TRUE(error.contains("syntax error")) << error.toStdString();
  EXPECT_TRUE(error.contains("rig.yml")) << error.toStdString();
  EXPECT_FALSE(task.isRunning());
}

TEST(FileReadTask, CancelLeavesEverythingAsItWas) {
  QMainWindow window;
  window.show();
  FileReadTask task(window.statusBar());
  auto gate = std::make_shared<Gate>();
  bool applied = false;
  bool failed = false;
  task.start(
      "stalled.swarmproj",
      [gate, &applied]() -> FileReadTask::Apply {
        gate->Wait();
        return [&applied] { applied = true; };
      },
      [&](const QString&) { failed = true; });
  QCoreApplication::processEvents();
  EXPECT_TRUE(task.progressWidget()->isVisible());
  EXPECT_TRUE(FileReadTask::AnyReadStillRunning());
  // The window is not frozen: events are processed while the read blocks.
  bool timer_fired = false;
  QTimer::singleShot(20, [&] { timer_fired = true; });
  EXPECT_TRUE(ProcessUntil([&] { return timer_fired; }));

  auto* cancel = task.progressWidget()->findChild<QToolButton*>("FileReadCancel");
  ASSERT_NE(cancel, nullptr);
  cancel->click();
  EXPECT_FALSE(task.isRunning());
  EXPECT_FALSE(task.progressWidget()->isVisible());
  gate->Open();
  EXPECT_TRUE(ProcessUntil([] { return !FileReadTask::AnyReadStillRunning(); }));
  for (int i = 0; i < 20; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  EXPECT_FALSE(applied);
  EXPECT_FALSE(failed);
}

TEST(FileReadTask, ANewReadReplacesTheOneBefore) {
  QMainWindow window;
  FileReadTask task(window.statusBar());
  auto gate = std::make_shared<Gate>();
  QString applied;
  task.start(
      "first",
      [gate, &applied]() -> FileReadTask::Apply {
        gate->Wait();
        return [&applied] { applied += "first"; };
      },
      nullptr);
  task.start(
      "second", [&applied]() -> FileReadTask::Apply { return [&applied] { applied += "second"; }; },
      nullptr);
  ASSERT_TRUE(ProcessUntil([&] { return !applied.isEmpty(); }));
  gate->Open();
  EXPECT_TRUE(ProcessUntil([] { return !FileReadTask::AnyReadStillRunning(); }));
  for (int i = 0; i < 20; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  EXPECT_EQ(applied, "second");
}

TEST(FileReadTask, TheTaskMayGoBeforeItsWorker) {
  auto gate = std::make_shared<Gate>();
  bool applied = false;
  {
    QMainWindow window;
    FileReadTask task(window.statusBar());
    task.start(
        "slow",
        [gate, &applied]() -> FileReadTask::Apply {
          gate->Wait();
          return [&applied] { applied = true; };
        },
        nullptr);
  }
  gate->Open();
  EXPECT_TRUE(ProcessUntil([] { return !FileReadTask::AnyReadStillRunning(); }));
  for (int i = 0; i < 20; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  EXPECT_FALSE(applied);
}

TEST(FileReadTask, ReadWaitsWithoutFreezingAndReturnsTheResult) {
  QMainWindow window;
  FileReadTask task(window.statusBar());
  QString error;
  bool ticked = false;
  QTimer::singleShot(10, [&] { ticked = true; });
  const std::optional<int> value = task.read<int>(
      "slow.csv",
      [] {
        QThread::msleep(100);
        return 7;
      },
      &error);
  ASSERT_TRUE(value.has_value());
  EXPECT_EQ(*value, 7);
  EXPECT_TRUE(ticked);  // events ran while the read took its time
  EXPECT_TRUE(error.isEmpty());
  const std::optional<int> failed = task.read<int>(
      "bad.csv",
      []() -> int {
        throw Error(ErrorCode::kParse, "bad row", {"bad.csv", 2, ""});
      },
      &error);
  EXPECT_FALSE(failed.has_value());
  EXPECT_TRUE(error.contains("bad row")) << error.toStdString();
}

TEST(FileReadTask, CancelEndsTheWaitAndDropsTheResult) {
  QMainWindow window;
  window.show();
  FileReadTask task(window.statusBar());
  auto gate = std::make_shared<Gate>();
  QTimer::singleShot(50, [&] {
    EXPECT_TRUE(task.progressWidget()->isVisible());
    task.progressWidget()->findChild<QToolButton*>("FileReadCancel")->click();
  });
  QString error = "unchanged";
  const std::optional<int> value = task.read<int>(
      "stalled.swarmproj",
      [gate] {
        gate->Wait();
        return 1;
      },
      &error);
  EXPECT_FALSE(value.has_value());
  EXPECT_TRUE(error.isEmpty());  // cancelled, not failed
  gate->Open();
  EXPECT_TRUE(ProcessUntil([] { return !FileReadTask::AnyReadStillRunning(); }));
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
