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
