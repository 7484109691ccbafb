#include "app/calibration_wizard.h"

#include "app/calibration_wizard_support.h"
#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/video_source.h"
#include "widgets/document/document.h"
#include "widgets/document/error_text.h"
#include "widgets/document/local_path.h"
#include "widgets/image_views/annotated_image_widget.h"
#include "widgets/image_views/gray_image.h"
#include "widgets/tasks/background_task.h"

#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>
#include <opencv2/core.hpp>

#include <cmath>
#include <functional>

namespace swarmtrack {
namespace calibration_wizard {

QVector<QPointF> ToQPoints(const std::vector<cv::Point2f>& points) {
  QVector<QPointF> result;
  result.reserve(static_cast<int>(points.size()));
  for (const cv::Point2f& point : points) result.append(QPointF(point.x, point.y));
  return result;
}

QString Pixels(double value) {
  return std::isfinite(value) ? QString::number(value, 'f', 3) : QStringLiteral("–");
}

QString UseText(ViewUse use) {
  switch (use) {
    case ViewUse::kUsed:
      return CalibrationWizard::tr("used");
    case ViewUse::kHeldOut:
      return CalibrationWizard::tr("held out for the check");
    case ViewUse::kExcludedByUser:
      return CalibrationWizard::tr("excluded");
    case ViewUse::kBoardNotFound:
      return CalibrationWizard::tr("board not found");
    case ViewUse::kLeftOutlier:
      return CalibrationWizard::tr("left outlier");
    case ViewUse::kRightOutlier:
      return CalibrationWizard::tr("right outlier");
    case ViewUse::kStereoOutlier:
      return CalibrationWizard::tr("stereo outlier");
  }
  return {};
}

QString RunStageText(const QString& stage) {
  if (stage == "find board") return CalibrationWizard::tr("Finding the board");
  if (stage == "calibrate") return CalibrationWizard::tr("Calibrating");
  return StageText(stage);
}

// A progress bar's text: stage, count and the step's detail.
void ShowProgress(QProgressBar* bar, const QString& stage, qint64 done, qint64 total,
                  const QString& message) {
  bar->setRange(0, static_cast<int>(std::max<qint64>(total, 1)));
  bar->setValue(static_cast<int>(done));
  QString text =
      CalibrationWizard::tr("%1: %2 of %3").arg(RunStageText(stage)).arg(done).arg(total);
  if (!message.isEmpty()) text += QStringLiteral(" (%1)").arg(message);
  bar->setFormat(text);
}

// A fresh task per run, its progress on `bar` and its end to `done`.
// Stopping deletes it (the destructor cancels and waits), which also drops
// its end still queued for the GUI thread: a stopped run is never taken for
// the next one.
BackgroundTask* StartRun(QObject* page, QProgressBar* bar,
                         std::function<void(RunStatus, const QString&)> done,
                         BackgroundTask::Work work) {
  auto* task = new BackgroundTask(page);
  QObject::connect(
      task, &BackgroundTask::progress, bar,
      [bar](const QString& stage, qint64 done_units, qint64 total, const QString& message, double,
            double) { ShowProgress(bar, stage, done_units, total, message); });
  QObject::connect(task, &BackgroundTask::finished, page, std::move(done));
  task->start(std::move(work));
  return task;
}

void StopRun(BackgroundTask** task) {
  delete *task;
  *task = nullptr;
}

}  // namespace calibration_wizard

using namespace calibration_wizard;  // the pages' shared helpers

// ----- the wizard -----------------------------------------------------------

CalibrationWizard::CalibrationWizard(QWidget* parent)
    : QWizard(parent), state_(std::make_unique<CalibrationWizardState>()) {
  setObjectName("CalibrationWizard");
  setWindowTitle(tr("Calibrate Cameras"));
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  sources_page_ = new CalibrationSourcesPage(state_.get(), this);
  views_page_ = new CalibrationViewsPage(state_.get(), this);
  report_page_ = new CalibrationReportPage(state_.get(), this);
  setPage(kSourcesPage, sources_page_);
  setPage(kViewsPage, views_page_);
  setPage(kReportPage, report_page_);
  setButtonText(QWizard::FinishButton, tr("&Save Rig"));
  connect(report_page_, &CalibrationReportPage::calibrationFinished, this,
          &CalibrationWizard::calibrationFinished);
  connect(views_page_, &CalibrationViewsPage::searchFinished, this,
          &CalibrationWizard::searchFinished);
  for (QWizardPage* page :
       {static_cast<QWizardPage*>(sources_page_), static_cast<QWizardPage*>(views_page_)}) {
    connect(page, &QWizardPage::completeChanged, this, &CalibrationWizard::advanceWhenComplete);
  }
  resize(1100, 780);
}

CalibrationWizard::~CalibrationWizard() {
  // The workers write into state_, which goes before the pages do.
  views_page_->cleanupPage();
  report_page_->cleanupPage();
}

void CalibrationWizard::setSources(const QString& left, const QString& right) {
  sources_page_->leftEdit()->setText(left);
  sources_page_->rightEdit()->setText(right);
}

void CalibrationWizard::setBoard(const BoardSpec& board) {
  sources_page_->patternCombo()->setCurrentIndex(static_cast<int>(board.pattern));
  sources_page_->columnsSpin()->setValue(board.columns);
  sources_page_->rowsSpin()->setValue(board.rows);
  sources_page_->squareSpin()->setValue(board.square_size);
  sources_page_->unitsEdit()->setText(QString::fromStdString(board.units));
}

void CalibrationWizard::setFrameStep(int step) { sources_page_->stepSpin()->setValue(step); }

void CalibrationWizard::setProject(Document* project, const QString& folder) {
  state_->project = project;
  state_->project_folder = folder;
  if (!project) return;
  // The wizard is modeless: the project may change under it.
  connect(project, &Document::frameSourcesChanged, report_page_,
          &CalibrationReportPage::updateProjectFit);
  connect(project, &Document::contentsReplaced, report_page_,
          &CalibrationReportPage::updateProjectFit);
}

void CalibrationWizard::setAutoAdvance(bool enabled, PageId last_page) {
  auto_advance_ = enabled;
  auto_advance_last_ = last_page;
  advanceWhenComplete();
}

void CalibrationWizard::advanceWhenComplete() {
  if (!auto_advance_ || currentPage() == nullptr || currentId() >= auto_advance_last_) return;
  if (currentPage()->isComplete()) QTimer::singleShot(0, this, &QWizard::next);
}

void CalibrationWizard::accept() {
  if (!state_->result) return;
  const QString path = report_page_->pathEdit()->text().trimmed();
  try {
    WriteRig(LocalPath(path), state_->result->rig);
  } catch (const std::exception& error) {
    QMessageBox::warning(this, tr("Could not save the rig"),
                         tr("The rig could not be written; the calibration is kept, so you can "
                            "choose another file.\n\n%1")
                             .arg(ErrorText(error, path)));
    return;
  }
  saved_ = true;
  emit rigSaved(path, report_page_->useInProjectCheck()->isChecked());
  QWizard::accept();
}

void CalibrationWizard::reject() {
  if (state_->result && !saved_) {
    const auto answer = QMessageBox::question(
        this, tr("Discard the calibration?"),
        tr("The calibration has not been saved. Close the wizard and discard it?"),
        QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Discard) return;
  }
  QWizard::reject();
}

}  // namespace swarmtrack
