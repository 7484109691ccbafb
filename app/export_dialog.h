#pragma once

#include "core/tracks/track_export.h"
#include "core/tracks/track_selection.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;

namespace swarmtrack {

// File > Export...: the format, which tracks, and the file. xypts needs a
// calibration (image heights); "selected" needs a selection.
class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  ExportDialog(bool has_rig, bool has_selection, QWidget* parent = nullptr);

  TracksFormat format() const;
  // kAll, kVerified or kIds (the caller fills in the selected ids).
  TrackSelection::Kind selectionKind() const;
  QString path() const;

  QComboBox* formatCombo() const { return format_; }
  QLineEdit* pathEdit() const { return path_; }
  // The files the export writes (DLTdv8: the set named by the path's prefix).
  QLabel* filesLabel() const { return files_; }

 private:
  void browse();
  void updateOk();
  void updateFiles();

  QComboBox* format_ = nullptr;
  QRadioButton* all_ = nullptr;
  QRadioButton* selected_ = nullptr;
  QRadioButton* verified_ = nullptr;
  QLineEdit* path_ = nullptr;
  QLabel* files_ = nullptr;
  QPushButton* ok_ = nullptr;
};

}  // namespace swarmtrack
