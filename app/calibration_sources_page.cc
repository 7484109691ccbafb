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
#include "widgets/panels/form_row.h"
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
  AddFormRow(form, tr("Board &size:"), size_row, columns_);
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
  AddFormRow(form, tr("S&quare size:"), square_row, square_);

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
  AddFormRow(form, tr("&Frames:"), range_row, first_);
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

}  // namespace swarmtrack
