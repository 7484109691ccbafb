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

}  // namespace swarmtrack
