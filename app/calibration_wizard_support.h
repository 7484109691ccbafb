#pragma once

// What the calibration wizard's pages share (app/calibration_*.cc).

#include "core/calibration/stereo_calibration.h"
#include "widgets/tasks/background_task.h"

#include <QPointF>
#include <QString>
#include <QVector>
#include <opencv2/core.hpp>

#include <functional>
#include <vector>

class QObject;
class QProgressBar;

namespace swarmtrack::calibration_wizard {

QVector<QPointF> ToQPoints(const std::vector<cv::Point2f>& points);
// A reprojection error in pixels, or a dash when unknown.
QString Pixels(double value);
// How a view is used, in words.
QString UseText(ViewUse use);
QString RunStageText(const QString& stage);
// A progress bar's text: stage, count and the step's detail.
void ShowProgress(QProgressBar* bar, const QString& stage, qint64 done, qint64 total,
                  const QString& message);
// A fresh task per run, its progress on `bar` and its end to `done`.
// Stopping deletes it (the destructor cancels and waits), which also drops
// its end still queued for the GUI thread: a stopped run is never taken for
// the next one.
BackgroundTask* StartRun(QObject* page, QProgressBar* bar,
                         std::function<void(RunStatus, const QString&)> done,
                         BackgroundTask::Work work);
void StopRun(BackgroundTask** task);

}  // namespace swarmtrack::calibration_wizard
