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

using namespace calibration_wizard;  // the pages' shared helpers

// ----- page 3: report -------------------------------------------------------

namespace {
enum ReportColumn {
  kReportViewColumn,
  kReportFrameColumn,
  kReportUseColumn,
  kReportLeftColumn,
  kReportRightColumn,
  kReportStereoColumn,
  kReportColumnCount
};
}

CalibrationReportPage::CalibrationReportPage(CalibrationWizardState* state, QWidget* parent)
    : QWizardPage(parent), state_(state) {
  setTitle(tr("Report"));
  setSubTitle(
      tr("How well the model fits the corners, per camera and per view, and how well "
         "it predicts views it was not fitted to."));
  setCommitPage(false);
  progress_ = new QProgressBar;
  cancel_ = new QPushButton(tr("Cancel"));
  auto* progress_row = new QHBoxLayout;
  progress_row->addWidget(progress_, 1);
  progress_row->addWidget(cancel_);
  summary_ = new QLabel;
  summary_->setObjectName("CalibrationSummaryLabel");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* chart = new QChart;
  chart->setTitle(tr("Reprojection error per view"));
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setAnimationOptions(QChart::NoAnimation);
  auto* chart_view = new QChartView(chart);
  chart_view->setObjectName("CalibrationErrorChart");
  chart_view->setRenderHint(QPainter::Antialiasing);
  chart_view->setMinimumHeight(240);
  chart_view_ = chart_view;

  table_ = new QTableWidget(0, kReportColumnCount);
  table_->setObjectName("CalibrationReportTable");
  table_->setHorizontalHeaderLabels(
      {tr("View"), tr("Frame"), tr("Use"), tr("Left (px)"), tr("Right (px)"), tr("Stereo (px)")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->setMinimumWidth(420);
  auto* middle = new QSplitter(Qt::Horizontal);
  middle->addWidget(chart_view);
  middle->addWidget(table_);
  middle->setStretchFactor(0, 3);
  middle->setSizes({600, 470});

  path_ = new QLineEdit;
  path_->setObjectName("RigPathEdit");
  auto* browse = new QPushButton(tr("Browse..."));
  use_in_project_ = new QCheckBox(tr("&Use it in the current project"));
  use_in_project_->setObjectName("UseInProjectCheck");
  use_in_project_->setChecked(true);
  project_fit_ = new QLabel;
  project_fit_->setObjectName("ProjectFitLabel");
  project_fit_->setWordWrap(true);
  project_fit_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  project_fit_->setStyleSheet("color: #b03a2e");
  project_fit_->hide();
  scale_button_ = new QPushButton(tr("Chec&k Scale..."));
  scale_button_->setToolTip(
      tr("Click two points a known distance apart in both images and "
         "compare the measured distance with the true one."));
  auto* save_row = new QHBoxLayout;
  save_row->addWidget(new QLabel(tr("Save the rig as:")));
  save_row->addWidget(path_, 1);
  save_row->addWidget(browse);
  save_row->addWidget(use_in_project_);
  save_row->addWidget(scale_button_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(progress_row);
  layout->addWidget(summary_);
  layout->addWidget(middle, 1);
  layout->addLayout(save_row);
  layout->addWidget(project_fit_);

  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (task_) task_->cancel();
  });
  connect(path_, &QLineEdit::textChanged, this, &QWizardPage::completeChanged);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save Rig"), path_->text(),
                                                      tr("Rig (*.yml *.yaml *.xml *.json)"));
    if (!path.isEmpty()) path_->setText(path);
  });
  connect(scale_button_, &QPushButton::clicked, this, [this] {
    ScaleCheckDialog dialog(state_, this);
    dialog.exec();
  });
}

CalibrationReportPage::~CalibrationReportPage() { cleanupPage(); }

bool CalibrationReportPage::isCalibrating() const { return task_ && task_->isRunning(); }

void CalibrationReportPage::initializePage() {
  StopRun(&task_);  // before the result it writes into is reset
  state_->result.reset();
  pending_.reset();
  error_.clear();
  summary_->setText(tr("Calibrating..."));
  table_->setRowCount(0);
  static_cast<QChartView*>(chart_view_)->chart()->removeAllSeries();
  progress_->show();
  cancel_->show();
  scale_button_->setEnabled(false);
  if (path_->text().isEmpty()) {
    // The project's folder; else beside the recordings, never inside an image
    // folder. A name not taken yet: the project's own rig may be rig.yml.
    QString folder = state_->project_folder;
    if (folder.isEmpty()) folder = QFileInfo(QDir::cleanPath(state_->left_path)).absolutePath();
    const QDir dir(folder);
    QString name = QStringLiteral("rig.yml");
    for (int k = 2; dir.exists(name); ++k) name = QStringLiteral("rig-%1.yml").arg(k);
    path_->setText(dir.filePath(name));
  }
  const CalibrationViewSet views = state_->views;
  const StereoCalibrationOptions options = state_->options;
  std::optional<StereoCalibrationResult>* pending = &pending_;
  task_ = StartRun(
      this, progress_,
      [this](RunStatus status, const QString& error) { calibrationDone(status, error); },
      [=](const ProgressCallback& progress, const StopToken& stop) {
        *pending = CalibrateStereo(views, options, progress, stop);
        return (*pending)->status;
      });
  emit completeChanged();
}

void CalibrationReportPage::cleanupPage() { StopRun(&task_); }

void CalibrationReportPage::calibrationDone(RunStatus status, const QString& error) {
  progress_->hide();
  cancel_->hide();
  if (status == RunStatus::kSuccess && pending_) {
    state_->result = std::move(pending_);
    pending_.reset();
    showReport();
  } else if (status == RunStatus::kCancelled) {
    summary_->setText(
        tr("The calibration was cancelled. Go back to change the views or the "
           "options, and come here again to calibrate."));
  } else {
    error_ = error;
    summary_->setText(tr("<b>The calibration failed.</b><br>%1")
                          .arg(error.toHtmlEscaped().replace("\n", "<br>")));
  }
  emit completeChanged();
  emit calibrationFinished(state_->result.has_value());
}

void CalibrationReportPage::showReport() {
  const StereoRig& rig = state_->result->rig;
  const CalibrationReport& report = state_->result->report;
  const QString units = QString::fromStdString(rig.units);
  QString text = QStringLiteral("<table cellspacing=6>");
  const auto row = [&text](const QString& name, const QString& value) {
    text += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(name, value);
  };
  row(tr("Left camera"), tr("RMS %1 px over %2 views; focal length %3 px")
                             .arg(Pixels(report.left_rms))
                             .arg(report.views_left_used)
                             .arg(rig.left.K(0, 0), 0, 'f', 1));
  row(tr("Right camera"), tr("RMS %1 px over %2 views; focal length %3 px")
                              .arg(Pixels(report.right_rms))
                              .arg(report.views_right_used)
                              .arg(rig.right.K(0, 0), 0, 'f', 1));
  row(tr("Stereo pair"), tr("RMS %1 px over %2 views; baseline %3 %4")
                             .arg(Pixels(report.stereo_rms))
                             .arg(report.views_stereo_used)
                             .arg(rig.Baseline(), 0, 'g', 5)
                             .arg(units));
  if (report.holdout_pairs > 0) {
    row(tr("Held-out views"),
        tr("%1 views, %2 corner pairs: epipolar distance mean %3 px, median %4 px, max %5 px; "
           "board length error mean %6 %, max %7 %")
            .arg(report.views_held_out)
            .arg(report.holdout_pairs)
            .arg(Pixels(report.holdout_epipolar_mean), Pixels(report.holdout_epipolar_median),
                 Pixels(report.holdout_epipolar_max),
                 Pixels(report.holdout_scale_error_mean_percent),
                 Pixels(report.holdout_scale_error_max_percent)));
  }
  for (const std::string& warning : report.warnings) {
    row(tr("Note"), QString::fromStdString(warning).toHtmlEscaped());
  }
  text += QStringLiteral("</table>");
  summary_->setText(text);

  table_->setRowCount(static_cast<int>(report.views.size()));
  auto* left = new QBarSet(tr("Left"));
  auto* right = new QBarSet(tr("Right"));
  auto* stereo = new QBarSet(tr("Stereo"));
  double highest = 0;
  for (int i = 0; i < table_->rowCount(); ++i) {
    const ViewReport& view = report.views[i];
    table_->setItem(i, kReportViewColumn, new QTableWidgetItem(QString::number(i)));
    table_->setItem(i, kReportFrameColumn, new QTableWidgetItem(QString::number(view.frame)));
    auto* use = new QTableWidgetItem(UseText(view.use));
    if (view.use != ViewUse::kUsed && view.use != ViewUse::kHeldOut) {
      use->setForeground(QColor(180, 40, 30));
    }
    table_->setItem(i, kReportUseColumn, use);
    table_->setItem(i, kReportLeftColumn, new QTableWidgetItem(Pixels(view.left_rms)));
    table_->setItem(i, kReportRightColumn, new QTableWidgetItem(Pixels(view.right_rms)));
    table_->setItem(i, kReportStereoColumn, new QTableWidgetItem(Pixels(view.stereo_rms)));
    // Every view has its bars (none where it was not fitted), so bar i is table row i.
    const auto value = [&highest](double v) {
      if (!std::isfinite(v)) return 0.0;
      highest = std::max(highest, v);
      return v;
    };
    left->append(value(view.left_rms));
    right->append(value(view.right_rms));
    stereo->append(value(view.stereo_rms));
  }
  table_->resizeColumnsToContents();
  auto* series = new QBarSeries;
  series->append(left);
  series->append(right);
  series->append(stereo);
  QChart* chart = static_cast<QChartView*>(chart_view_)->chart();
  for (QAbstractAxis* axis : chart->axes()) chart->removeAxis(axis);
  chart->addSeries(series);
  // A numeric axis labels every few views; category labels for each would not fit.
  const int count = table_->rowCount();
  auto* x = new QValueAxis;
  x->setRange(-0.5, count - 0.5);
  x->setLabelFormat(QStringLiteral("%d"));
  x->setTickType(QValueAxis::TicksDynamic);
  x->setTickAnchor(0);
  x->setTickInterval(count <= 15 ? 1 : (count <= 40 ? 5 : 10 * std::ceil(count / 150.0)));
  x->setTitleText(tr("View"));
  auto* y = new QValueAxis;
  y->setRange(0, highest > 0 ? highest * 1.1 : 1.0);
  y->setTitleText(tr("RMS error (px)"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  scale_button_->setEnabled(true);
  updateProjectFit();
}

void CalibrationReportPage::updateProjectFit() {
  std::optional<Error> mismatch;
  if (state_->project && state_->result) {
    mismatch = state_->project->rigMismatchFor(state_->result->rig, path_->text().trimmed());
  }
  // Checked only when it fits; the main window refuses a rig that does not anyway.
  use_in_project_->setEnabled(!mismatch);
  use_in_project_->setChecked(!mismatch);
  project_fit_->setVisible(mismatch.has_value());
  if (mismatch) {
    project_fit_->setText(
        tr("This rig does not fit the images of the open project, so it will not be used "
           "there: %1")
            .arg(QString::fromStdString(mismatch->what())));
  }
}

int CalibrationReportPage::chartBarCount() const {
  int count = 0;
  for (QAbstractSeries* series : static_cast<QChartView*>(chart_view_)->chart()->series()) {
    if (auto* bars = qobject_cast<QBarSeries*>(series)) {
      for (QBarSet* set : bars->barSets()) count += set->count();
    }
  }
  return count;
}

bool CalibrationReportPage::isComplete() const {
  return state_->result.has_value() && !path_->text().trimmed().isEmpty();
}

}  // namespace swarmtrack
