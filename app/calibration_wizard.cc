#include "app/calibration_wizard.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/video_source.h"
#include "widgets/annotated_image_widget.h"
#include "widgets/background_task.h"
#include "widgets/document.h"
#include "widgets/error_text.h"
#include "widgets/gray_image.h"
#include "widgets/local_path.h"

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
namespace {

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

}  // namespace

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

// ----- page 1: sources and board --------------------------------------------

CalibrationSourcesPage::CalibrationSourcesPage(CalibrationWizardState* state, QWidget* parent)
    : QWizardPage(parent), state_(state) {
  setTitle(tr("Recordings and board"));
  setSubTitle(
      tr("Two synchronized videos or image folders of a calibration board, moved and "
         "tilted through the volume where the animals fly."));
  auto* form = new QFormLayout;
  left_edit_ = new QLineEdit;
  left_edit_->setObjectName("LeftSourceEdit");
  right_edit_ = new QLineEdit;
  right_edit_->setObjectName("RightSourceEdit");
  form->addRow(tr("&Left camera:"), sourceRow(left_edit_, tr("Left Camera Recording")));
  form->addRow(tr("&Right camera:"), sourceRow(right_edit_, tr("Right Camera Recording")));

  pattern_ = new QComboBox;
  pattern_->addItem(tr("Chessboard"));
  pattern_->addItem(tr("Circle grid"));
  pattern_->addItem(tr("Asymmetric circle grid"));
  form->addRow(tr("&Pattern:"), pattern_);
  columns_ = new QSpinBox;
  columns_->setRange(2, 200);
  columns_->setValue(9);
  rows_ = new QSpinBox;
  rows_->setRange(2, 200);
  rows_->setValue(6);
  auto* size_row = new QHBoxLayout;
  size_row->addWidget(columns_);
  size_row->addWidget(new QLabel(QStringLiteral("×")));
  size_row->addWidget(rows_);
  size_row->addStretch();
  const QString size_tip =
      tr("Inner corners per row and per column (for circle grids: circles). "
         "A chessboard of 10 × 7 squares has 9 × 6 inner corners.");
  columns_->setToolTip(size_tip);
  rows_->setToolTip(size_tip);
  form->addRow(tr("Board &size:"), size_row);
  square_ = new QDoubleSpinBox;
  square_->setDecimals(5);
  square_->setRange(0.00001, 1000);
  square_->setValue(0.025);
  square_->setToolTip(
      tr("The distance between neighbouring corners (or circle centres), "
         "measured on the printed board. It fixes the scale of the rig."));
  units_ = new QLineEdit(QStringLiteral("m"));
  units_->setMaximumWidth(80);
  auto* square_row = new QHBoxLayout;
  square_row->addWidget(square_);
  square_row->addWidget(units_);
  square_row->addStretch();
  form->addRow(tr("S&quare size:"), square_row);

  step_ = new QSpinBox;
  step_->setRange(0, 100000);
  step_->setValue(0);
  step_->setSpecialValueText(tr("Automatic (about 60 frames)"));
  step_->setToolTip(
      tr("Look at every k-th frame. Neighbouring video frames show nearly the "
         "same board pose and add little."));
  form->addRow(tr("Use every &k-th frame:"), step_);
  first_ = new QSpinBox;
  first_->setRange(0, 10000000);
  last_ = new QSpinBox;
  last_->setRange(-1, 10000000);
  last_->setValue(-1);
  last_->setSpecialValueText(tr("The end"));
  auto* range_row = new QHBoxLayout;
  range_row->addWidget(first_);
  range_row->addWidget(new QLabel(tr("to")));
  range_row->addWidget(last_);
  range_row->addStretch();
  form->addRow(tr("&Frames:"), range_row);
  setLayout(form);
  for (QLineEdit* edit : {left_edit_, right_edit_}) {
    connect(edit, &QLineEdit::textChanged, this, &QWizardPage::completeChanged);
  }
}

QWidget* CalibrationSourcesPage::sourceRow(QLineEdit* edit, const QString& title) {
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  edit->setPlaceholderText(tr("A video file or a folder of numbered images"));
  layout->addWidget(edit);
  auto* browse = new QToolButton;
  browse->setText(tr("Browse"));
  browse->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(browse);
  menu->addAction(tr("Video File..."), this, [this, edit, title] {
    const QString path = QFileDialog::getOpenFileName(
        this, title, edit->text(), tr("Videos (*.avi *.mp4 *.mkv *.mov);;All (*)"));
    if (!path.isEmpty()) edit->setText(path);
  });
  menu->addAction(tr("Image Folder..."), this, [this, edit, title] {
    const QString path = QFileDialog::getExistingDirectory(this, title, edit->text());
    if (!path.isEmpty()) edit->setText(path);
  });
  browse->setMenu(menu);
  layout->addWidget(browse);
  return row;
}

bool CalibrationSourcesPage::isComplete() const {
  return !left_edit_->text().trimmed().isEmpty() && !right_edit_->text().trimmed().isEmpty();
}

bool CalibrationSourcesPage::validatePage() {
  BoardSpec board;
  board.pattern = static_cast<BoardPattern>(pattern_->currentIndex());
  board.columns = columns_->value();
  board.rows = rows_->value();
  board.square_size = square_->value();
  board.units = units_->text().trimmed().toStdString();
  CalibrationCollectOptions collect;
  collect.frame_step = step_->value();
  collect.first_frame = first_->value();
  collect.last_frame = last_->value();
  std::vector<std::string> problems = board.Validate();
  for (const std::string& problem : collect.Validate()) problems.push_back(problem);
  if (!problems.empty()) {
    QStringList lines;
    for (const std::string& problem : problems) lines << QString::fromStdString(problem);
    QMessageBox::warning(this, tr("Check the board"), lines.join("\n"));
    return false;
  }
  const QString left_path = left_edit_->text().trimmed();
  const QString right_path = right_edit_->text().trimmed();
  std::shared_ptr<FrameSource> left, right;
  QString opening = left_path;
  try {
    left = OpenFrameSource(LocalPath(left_path));
    opening = right_path;
    right = OpenFrameSource(LocalPath(right_path));
  } catch (const std::exception& error) {
    QMessageBox::warning(this, tr("Could not open the recording"), ErrorText(error, opening));
    return false;
  }
  state_->left = std::move(left);
  state_->right = std::move(right);
  state_->left_path = left_path;
  state_->right_path = right_path;
  state_->board = board;
  state_->collect = collect;
  return true;
}

// ----- page 2: views --------------------------------------------------------

namespace {
enum ViewColumn { kUseColumn, kFrameColumn, kLeftColumn, kRightColumn, kViewColumnCount };
}

CalibrationViewsPage::CalibrationViewsPage(CalibrationWizardState* state, QWidget* parent)
    : QWizardPage(parent), state_(state) {
  setTitle(tr("Views"));
  setSubTitle(
      tr("The frames where the board was found. Uncheck a view to leave it out; select "
         "one to see its corners, numbered from the red one."));
  progress_ = new QProgressBar;
  progress_->setTextVisible(true);
  cancel_ = new QPushButton(tr("Cancel Search"));
  status_ = new QLabel;
  status_->setObjectName("ViewsStatusLabel");
  status_->setWordWrap(true);
  auto* progress_row = new QHBoxLayout;
  progress_row->addWidget(progress_, 1);
  progress_row->addWidget(cancel_);

  table_ = new QTableWidget(0, kViewColumnCount);
  table_->setObjectName("CalibrationViewTable");
  table_->setHorizontalHeaderLabels({tr("Use"), tr("Frame"), tr("Left"), tr("Right")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setMinimumWidth(260);

  left_ = new AnnotatedImageWidget;
  right_ = new AnnotatedImageWidget;
  left_->setPlaceholderText(tr("Select a view"));
  right_->setPlaceholderText(tr("Select a view"));
  auto* images = new QSplitter(Qt::Horizontal);
  images->addWidget(left_);
  images->addWidget(right_);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(table_);
  split->addWidget(images);
  split->setStretchFactor(1, 3);

  auto* options = new QGroupBox(tr("Calibration options"));
  auto* form = new QFormLayout(options);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  world_ = new QComboBox;
  world_->addItem(tr("The left camera"));
  world_->addItem(tr("The board in the selected view"));
  world_->setToolTip(
      tr("Where the rig's origin and axes are: the left camera's centre and "
         "axes, or the first board corner of the selected view."));
  form->addRow(tr("&World frame:"), world_);
  floor_ = new QCheckBox(tr("The board's plane is the floor (z up toward the cameras)"));
  floor_->setChecked(true);
  form->addRow(QString(), floor_);
  outlier_factor_ = new QDoubleSpinBox;
  outlier_factor_->setRange(1.1, 100);
  outlier_factor_->setValue(StereoCalibrationOptions().outlier_factor);
  outlier_factor_->setToolTip(
      tr("A view whose error is this many times the median is left "
         "out and the cameras are calibrated again."));
  form->addRow(tr("&Outlier factor:"), outlier_factor_);
  min_views_ = new QSpinBox;
  min_views_->setRange(3, 1000);
  min_views_->setValue(StereoCalibrationOptions().min_views);
  form->addRow(tr("&Fewest views:"), min_views_);
  fit_k3_ = new QCheckBox(tr("Fit the third radial distortion term (wide-angle lenses)"));
  form->addRow(QString(), fit_k3_);
  connect(world_, &QComboBox::currentIndexChanged, this,
          [this] { floor_->setEnabled(world_->currentIndex() == 1); });
  floor_->setEnabled(false);
  connect(min_views_, &QSpinBox::valueChanged, this, [this] { updateStatus(); });

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(progress_row);
  layout->addWidget(status_);
  layout->addWidget(split, 1);
  layout->addWidget(options);

  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (task_) task_->cancel();
  });
  connect(table_, &QTableWidget::currentCellChanged, this,
          [this](int row, int, int, int) { showView(row); });
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (item->column() != kUseColumn) return;
    const int view = item->row();
    if (view < 0 || view >= static_cast<int>(state_->views.views.size())) return;
    state_->views.views[view].included = item->checkState() == Qt::Checked;
    updateStatus();
  });
}

CalibrationViewsPage::~CalibrationViewsPage() { cleanupPage(); }

bool CalibrationViewsPage::isSearching() const { return task_ && task_->isRunning(); }

void CalibrationViewsPage::initializePage() {
  StopRun(&task_);  // before the state it writes into is reset
  state_->views = {};
  state_->result.reset();
  searched_ = false;
  error_.clear();
  table_->setRowCount(0);
  left_->setImage({});
  right_->setImage({});
  progress_->show();
  cancel_->show();
  cancel_->setEnabled(true);
  ShowProgress(progress_, "find board", 0, 0, {});
  status_->setText(tr("Looking for the board in both recordings..."));
  // The worker alone uses the sources until finished() arrives.
  auto left = state_->left;
  auto right = state_->right;
  const BoardSpec board = state_->board;
  const CalibrationCollectOptions collect = state_->collect;
  CalibrationViewSet* views = &state_->views;
  task_ = StartRun(
      this, progress_,
      [this](RunStatus status, const QString& error) { searchDone(status, error); },
      [=](const ProgressCallback& progress, const StopToken& stop) {
        RunStatus status = RunStatus::kSuccess;
        *views = CollectCalibrationViews(*left, *right, board, collect, progress, stop, &status);
        return status;
      });
  emit completeChanged();
}

void CalibrationViewsPage::cleanupPage() { StopRun(&task_); }

void CalibrationViewsPage::searchDone(RunStatus status, const QString& error) {
  searched_ = true;
  cancel_->setEnabled(false);
  if (status == RunStatus::kFailed) {
    error_ = error;
    progress_->hide();
    status_->setText(
        tr("<b>The search failed.</b> %1").arg(error.toHtmlEscaped().replace("\n", "<br>")));
    emit completeChanged();
    emit searchFinished();
    return;
  }
  progress_->hide();
  cancel_->hide();
  fillTable();
  updateStatus();
  if (status == RunStatus::kCancelled) {
    status_->setText(status_->text() + " " +
                     tr("(Search stopped: only the frames looked at so far are listed.)"));
  }
  emit completeChanged();
  emit searchFinished();
}

void CalibrationViewsPage::fillTable() {
  const QSignalBlocker blocker(table_);
  const std::vector<CalibrationView>& views = state_->views.views;
  table_->setRowCount(static_cast<int>(views.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const CalibrationView& view = views[row];
    auto* use = new QTableWidgetItem;
    const bool both = view.left && view.right;
    use->setFlags(both ? Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable
                       : Qt::ItemIsSelectable);
    use->setCheckState(both && view.included ? Qt::Checked : Qt::Unchecked);
    table_->setItem(row, kUseColumn, use);
    table_->setItem(row, kFrameColumn, new QTableWidgetItem(QString::number(view.frame)));
    table_->setItem(row, kLeftColumn, new QTableWidgetItem(view.left ? tr("found") : tr("–")));
    table_->setItem(row, kRightColumn, new QTableWidgetItem(view.right ? tr("found") : tr("–")));
  }
  table_->resizeColumnsToContents();
  // Wide enough for every column in any language, beside the previews.
  int width = 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width() + 16;
  for (int column = 0; column < table_->columnCount(); ++column)
    width += table_->columnWidth(column);
  table_->setMinimumWidth(width);
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (views[row].left && views[row].right) {
      table_->setCurrentCell(row, kFrameColumn);
      showView(row);
      break;
    }
  }
}

void CalibrationViewsPage::showView(int row) {
  if (isSearching() || row < 0 || row >= static_cast<int>(state_->views.views.size())) return;
  const CalibrationView& view = state_->views.views[row];
  for (int camera = 0; camera < 2; ++camera) {
    AnnotatedImageWidget* widget = camera == 0 ? left_ : right_;
    FrameSource& source = camera == 0 ? *state_->left : *state_->right;
    const auto& points = camera == 0 ? view.left : view.right;
    try {
      widget->setImage(GrayFrameToQImage(source.Frame(view.frame)));
    } catch (const std::exception& error) {
      widget->setImage({});
      widget->setPlaceholderText(ErrorText(error));
    }
    widget->setOrderedPoints(points ? ToQPoints(*points) : QVector<QPointF>{});
  }
}

int CalibrationViewsPage::usableViewCount() const {
  int count = 0;
  for (const CalibrationView& view : state_->views.views) {
    count += view.included && view.left && view.right;
  }
  return count;
}

void CalibrationViewsPage::updateStatus() {
  if (!searched_ || !error_.isEmpty()) return;
  const CalibrationViewSet& set = state_->views;
  int left = 0, right = 0;
  for (const CalibrationView& view : set.views) {
    left += view.left.has_value();
    right += view.right.has_value();
  }
  const int usable = usableViewCount();
  QString text = tr("%n frame(s) looked at; the board was found in %1 left and %2 right; in use: "
                    "%3 with the board in both cameras.",
                    nullptr, static_cast<int>(set.views.size()))
                     .arg(left)
                     .arg(right)
                     .arg(usable);
  if (usable < min_views_->value()) {
    text += " <b>" +
            tr("At least %1 are needed: check the board size (inner corners) or use more frames.")
                .arg(min_views_->value()) +
            "</b>";
  }
  status_->setText(text);
  emit completeChanged();
}

bool CalibrationViewsPage::isComplete() const {
  return searched_ && !isSearching() && error_.isEmpty() &&
         usableViewCount() >= min_views_->value();
}

bool CalibrationViewsPage::validatePage() {
  StereoCalibrationOptions options;
  options.board = state_->board;
  options.min_views = min_views_->value();
  options.outlier_factor = outlier_factor_->value();
  options.fix_k3 = !fit_k3_->isChecked();
  options.world_frame =
      world_->currentIndex() == 1 ? WorldFrame::kBoardPose : WorldFrame::kLeftCamera;
  options.board_as_floor = floor_->isChecked();
  if (options.world_frame == WorldFrame::kBoardPose) {
    const int row = table_->currentRow();
    if (row < 0 || !state_->views.views[row].left) {
      QMessageBox::warning(this, tr("Choose the board view"),
                           tr("Select a view whose board the left camera saw: its board "
                              "becomes the world frame."));
      return false;
    }
    options.world_view = row;
  }
  state_->options = options;
  return true;
}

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

// ----- scale check ----------------------------------------------------------

ScaleCheckDialog::ScaleCheckDialog(const CalibrationWizardState* state, QWidget* parent)
    : QDialog(parent), state_(state) {
  setWindowTitle(tr("Check Scale"));
  view_ = new QComboBox;
  for (size_t i = 0; i < state_->views.views.size(); ++i) {
    const CalibrationView& view = state_->views.views[i];
    view_->addItem(tr("Frame %1").arg(view.frame), static_cast<int>(i));
  }
  left_ = new AnnotatedImageWidget;
  right_ = new AnnotatedImageWidget;
  for (AnnotatedImageWidget* picker : {left_, right_}) {
    picker->setPickingEnabled(true);
    picker->setMinimumSize(420, 340);
  }
  length_ = new QDoubleSpinBox;
  length_->setDecimals(5);
  length_->setRange(0.00001, 100000);
  length_->setValue(state_->board.square_size * (state_->board.columns - 1));
  length_->setSuffix(" " + QString::fromStdString(state_->board.units));
  measure_ = new QPushButton(tr("&Measure"));
  result_ =
      new QLabel(tr("Click point A, then point B, in the left image and the same two "
                    "points in the right image."));
  result_->setObjectName("ScaleResultLabel");
  result_->setWordWrap(true);
  auto* clear = new QPushButton(tr("&Clear Points"));
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("View:")));
  top->addWidget(view_);
  top->addStretch();
  top->addWidget(new QLabel(tr("True distance A–B:")));
  top->addWidget(length_);
  top->addWidget(measure_);
  top->addWidget(clear);
  auto* images = new QHBoxLayout;
  images->addWidget(left_);
  images->addWidget(right_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(images, 1);
  layout->addWidget(result_);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(view_, &QComboBox::currentIndexChanged, this, &ScaleCheckDialog::showView);
  connect(left_, &AnnotatedImageWidget::imageClicked, this,
          [this](const QPointF& pixel) { picked(0, pixel); });
  connect(right_, &AnnotatedImageWidget::imageClicked, this,
          [this](const QPointF& pixel) { picked(1, pixel); });
  connect(measure_, &QPushButton::clicked, this, &ScaleCheckDialog::measure);
  connect(clear, &QPushButton::clicked, this, [this] {
    for (auto& camera : points_) {
      for (auto& point : camera) point.reset();
    }
    updateMarkers();
  });
  showView(0);
  updateMarkers();
}

void ScaleCheckDialog::showView(int index) {
  if (index < 0 || index >= view_->count()) return;
  const CalibrationView& view = state_->views.views[view_->itemData(index).toInt()];
  for (int camera = 0; camera < 2; ++camera) {
    AnnotatedImageWidget* picker = camera == 0 ? left_ : right_;
    FrameSource& source = camera == 0 ? *state_->left : *state_->right;
    try {
      picker->setImage(GrayFrameToQImage(source.Frame(view.frame)));
    } catch (const std::exception& error) {
      picker->setImage({});
      picker->setPlaceholderText(ErrorText(error));
    }
  }
}

void ScaleCheckDialog::setPoint(int camera, int point, const QPointF& pixel) {
  points_[camera][point] = pixel;
  updateMarkers();
}

void ScaleCheckDialog::picked(int camera, const QPointF& pixel) {
  // A, then B, then A again: the next click replaces the older point.
  const int point = !points_[camera][0] ? 0 : (!points_[camera][1] ? 1 : 0);
  if (point == 0) points_[camera][1].reset();
  setPoint(camera, point, pixel);
}

void ScaleCheckDialog::updateMarkers() {
  const QColor colors[2] = {QColor(255, 80, 40), QColor(40, 200, 255)};
  bool all = true;
  for (int camera = 0; camera < 2; ++camera) {
    QVector<AnnotatedImageWidget::Marker> markers;
    for (int point = 0; point < 2; ++point) {
      if (points_[camera][point]) {
        markers.append({*points_[camera][point], colors[point], point == 0 ? "A" : "B"});
      } else {
        all = false;
      }
    }
    (camera == 0 ? left_ : right_)->setMarkers(markers);
  }
  measure_->setEnabled(all && state_->result.has_value());
}

void ScaleCheckDialog::measure() {
  if (!state_->result) return;
  const auto pixel = [this](int camera, int point) {
    return Eigen::Vector2d(points_[camera][point]->x(), points_[camera][point]->y());
  };
  const ScaleObservation observation{pixel(0, 0), pixel(1, 0), pixel(0, 1), pixel(1, 1)};
  try {
    const ScaleReport report = CheckScale(state_->result->rig, {observation}, length_->value());
    const QString units = QString::fromStdString(state_->result->rig.units);
    result_->setText(tr("Measured %1 %2 for a true %3 %2: the scale is off by %4 %.")
                         .arg(report.mean_length, 0, 'g', 6)
                         .arg(units)
                         .arg(report.known_length, 0, 'g', 6)
                         .arg(report.mean_error_percent, 0, 'f', 3));
  } catch (const std::exception& error) {
    result_->setText(ErrorText(error));
  }
}

}  // namespace swarmtrack
