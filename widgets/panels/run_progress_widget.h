#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QWidget>

class QAction;
class QLabel;
class QProgressBar;
class QTimer;
class QToolButton;

namespace swarmtrack {

// The status bar's view of a background run: what runs, the stage, frame
// i of n, the rate in frames per second, the time left, and a Cancel button
// (the CancelRunAction). Hidden while nothing runs. Reports are shown at
// most a few times per second: in a window with OpenGL views every repaint
// composes the whole window, which is slow under software rendering.
class RunProgressWidget : public QWidget {
  Q_OBJECT

 public:
  RunProgressWidget(QAction* cancel, QWidget* parent = nullptr);

  // Shows the widget for a run called `title` (e.g. "Reconstruct").
  void begin(const QString& title);
  // A progress report of BackgroundTask (rate in units/s; seconds_left < 0 unknown).
  void report(const QString& stage, qint64 done, qint64 total, const QString& message, double rate,
              double seconds_left);
  // Hides the widget.
  void end();

  // The text beside the bar, e.g. "Reconstructing: frame 12 of 200, 8.1 frames/s, 23 s left".
  QString text() const;
  QProgressBar* bar() const { return bar_; }

  // A user's name of a controller stage ("detect" -> "Detecting blobs").
  static QString stageName(const QString& stage);

 private:
  struct Report {
    QString stage;
    qint64 done = 0;
    qint64 total = 0;
    QString message;
    double rate = 0;
    double seconds_left = -1;
  };
  void display(const Report& report);
  QString shown_stage_;

  QLabel* label_ = nullptr;
  QTimer* pending_timer_ = nullptr;
  QElapsedTimer shown_;
  Report pending_;
  QProgressBar* bar_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QString title_;
};

}  // namespace swarmtrack
