#include "app/export_dialog.h"

#include "core/tracks/dltdv_io.h"
#include "widgets/document/local_path.h"
#include "widgets/panels/form_row.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QStandardItemModel>
#include <QVBoxLayout>

namespace swarmtrack {
namespace {

// Default file suffix per format, as DLTdv8 names its files.
QString SuffixOf(TracksFormat format) {
  switch (format) {
    case TracksFormat::kCsv:
      return ".csv";
    case TracksFormat::kXypts:
      return "_xypts.csv";
    case TracksFormat::kXyzpts:
      return "_xyzpts.csv";
    case TracksFormat::kJson:
      return ".json";
  }
  return {};
}

}  // namespace

ExportDialog::ExportDialog(bool has_rig, bool has_selection, QWidget* parent) : QDialog(parent) {
  setObjectName("ExportDialog");
  setWindowTitle(tr("Export Tracks"));
  auto* form = new QFormLayout;

  format_ = new QComboBox(this);
  format_->setObjectName("ExportFormat");
  format_->addItem(tr("Tracks CSV"), static_cast<int>(TracksFormat::kCsv));
  format_->addItem(tr("DLTdv8 xyzpts CSV (3D points)"), static_cast<int>(TracksFormat::kXyzpts));
  format_->addItem(tr("DLTdv8 xypts CSV (image points)"), static_cast<int>(TracksFormat::kXypts));
  format_->addItem(tr("JSON with metadata (rig, units, parameters, version)"),
                   static_cast<int>(TracksFormat::kJson));
  if (!has_rig) {
    // DLTdv counts y up from the bottom edge: without image heights xypts cannot be written.
    auto* model = qobject_cast<QStandardItemModel*>(format_->model());
    QStandardItem* xypts = model->item(2);
    xypts->setEnabled(false);
    xypts->setToolTip(tr("Needs a calibration (the image heights)"));
  }
  form->addRow(tr("&Format:"), format_);

  auto* which = new QVBoxLayout;
  all_ = new QRadioButton(tr("&All tracks"), this);
  all_->setObjectName("ExportAll");
  selected_ = new QRadioButton(tr("&Selected tracks"), this);
  selected_->setObjectName("ExportSelected");
  selected_->setEnabled(has_selection);
  verified_ = new QRadioButton(tr("&Verified points only"), this);
  verified_->setObjectName("ExportVerified");
  all_->setChecked(true);
  auto* group = new QButtonGroup(this);
  for (QRadioButton* button : {all_, selected_, verified_}) {
    group->addButton(button);
    which->addWidget(button);
  }
  form->addRow(tr("Tracks:"), which);

  auto* file_row = new QHBoxLayout;
  path_ = new QLineEdit(this);
  path_->setObjectName("ExportPath");
  path_->setMinimumWidth(360);
  auto* browse = new QPushButton(tr("Browse..."), this);
  file_row->addWidget(path_, 1);
  file_row->addWidget(browse);
  AddFormRow(form, tr("F&ile:"), file_row, path_);
  // DLTdv8 reads a set of files named by one prefix: say which.
  files_ = new QLabel(this);
  files_->setObjectName("ExportFiles");
  files_->setWordWrap(true);
  files_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(QString(), files_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setText(tr("Export"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);

  connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
  connect(path_, &QLineEdit::textChanged, this, &ExportDialog::updateOk);
  connect(path_, &QLineEdit::textChanged, this, &ExportDialog::updateFiles);
  connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::updateFiles);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  updateOk();
  updateFiles();
}

TracksFormat ExportDialog::format() const {
  return static_cast<TracksFormat>(format_->currentData().toInt());
}

TrackSelection::Kind ExportDialog::selectionKind() const {
  if (selected_->isChecked()) return TrackSelection::Kind::kIds;
  if (verified_->isChecked()) return TrackSelection::Kind::kVerified;
  return TrackSelection::Kind::kAll;
}

QString ExportDialog::path() const { return path_->text(); }

void ExportDialog::browse() {
  const QString suffix = SuffixOf(format());
  QString path = QFileDialog::getSaveFileName(this, tr("Export Tracks"), path_->text(),
                                              tr("Export (*%1)").arg(suffix));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += suffix;
  path_->setText(path);
}

void ExportDialog::updateFiles() {
  const TracksFormat current = format();
  const QString path = path_->text().trimmed();
  if (path.isEmpty() || (current != TracksFormat::kXypts && current != TracksFormat::kXyzpts)) {
    files_->hide();
    return;
  }
  const DltdvFiles files = DltdvFileNames(DltdvPrefix(LocalPath(path)));
  std::vector<std::string> names = {files.xyzpts, files.track_ids};
  if (current == TracksFormat::kXypts) {
    names = {files.xypts, files.xyzpts, files.xyzres, files.offsets, files.track_ids};
  }
  QStringList shown;
  for (const std::string& name : names) {
    shown << QFileInfo(QFile::decodeName(name.c_str())).fileName();
  }
  files_->setText(tr("Writes %1").arg(shown.join(", ")));
  files_->show();
}

void ExportDialog::updateOk() { ok_->setEnabled(!path_->text().trimmed().isEmpty()); }

}  // namespace swarmtrack
