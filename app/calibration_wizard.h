#pragma once

#include "core/calibration/stereo_calibration.h"

#include <QDialog>
#include <QPointer>
#include <QWizard>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace swarmtrack {

class AnnotatedImageWidget;
class BackgroundTask;
class Document;
class FrameSource;

// What the wizard's pages share: the sources, the board, the views found and
// the result. Owned by the wizard.
struct CalibrationWizardState {
  std::shared_ptr<FrameSource> left, right;
  QString left_path, right_path;
  BoardSpec board;
  CalibrationCollectOptions collect;
  CalibrationViewSet views;
  StereoCalibrationOptions options;
  std::optional<StereoCalibrationResult> result;
  // The project the rig is for (CalibrationWizard::setProject); null for none.
  QPointer<Document> project;
  QString project_folder;  // where the rig is saved by default; empty: beside the recordings
};

class CalibrationSourcesPage;
class CalibrationViewsPage;
class CalibrationReportPage;

// Tools > Calibrate Cameras...: a stereo calibration from two synchronized
// recordings of a chessboard or circle grid. Pages: the sources and the
// board; the views found, each shown with its corners and included or not,
// with the calibration options; the report (errors per camera, per view in a
// bar chart, held-out checks, a scale check) and where to save rig.yml.
// The board search and the calibration run in the background with progress
// and Cancel. Finish writes the rig atomically and emits rigSaved().
class CalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kSourcesPage, kViewsPage, kReportPage };

  explicit CalibrationWizard(QWidget* parent = nullptr);
  ~CalibrationWizard() override;

  // Fills the first page, e.g. from the command line or a test.
  void setSources(const QString& left, const QString& right);
  void setBoard(const BoardSpec& board);
  void setFrameStep(int step);
  // The project the rig is meant for: "Use it in the current project" is
  // checked (and enabled) only when the calibrated rig fits its images, and
  // the rig is saved in `folder` by default (the project's). Without a
  // project, or with an empty folder, the rig goes beside the recordings.
  void setProject(Document* project, const QString& folder);
  // Go to the next page by itself whenever the current one is complete, up
  // to `last_page` (unattended screenshots and tests).
  void setAutoAdvance(bool enabled, PageId last_page = kReportPage);

  const CalibrationWizardState& state() const { return *state_; }
  CalibrationSourcesPage* sourcesPage() const { return sources_page_; }
  CalibrationViewsPage* viewsPage() const { return views_page_; }
  CalibrationReportPage* reportPage() const { return report_page_; }

 signals:
  // The rig was written to `path`; use_in_project: the user asked to load it.
  void rigSaved(const QString& path, bool use_in_project);
  // The views page has the search's result (or its error).
  void searchFinished();
  // The report page shows a finished calibration (or its error).
  void calibrationFinished(bool succeeded);

 public slots:
  void accept() override;
  // Asks before a calibration that was not saved is thrown away.
  void reject() override;

 private:
  void advanceWhenComplete();

  std::unique_ptr<CalibrationWizardState> state_;
  CalibrationSourcesPage* sources_page_ = nullptr;
  CalibrationViewsPage* views_page_ = nullptr;
  CalibrationReportPage* report_page_ = nullptr;
  bool auto_advance_ = false;
  PageId auto_advance_last_ = kReportPage;
  bool saved_ = false;
};

// Page 1: the two recordings, the board and which frames to look at.
class CalibrationSourcesPage : public QWizardPage {
  Q_OBJECT

 public:
  CalibrationSourcesPage(CalibrationWizardState* state, QWidget* parent = nullptr);

  bool isComplete() const override;
  bool validatePage() override;

  QLineEdit* leftEdit() const { return left_edit_; }
  QLineEdit* rightEdit() const { return right_edit_; }
  QComboBox* patternCombo() const { return pattern_; }
  QSpinBox* columnsSpin() const { return columns_; }
  QSpinBox* rowsSpin() const { return rows_; }
  QDoubleSpinBox* squareSpin() const { return square_; }
  QLineEdit* unitsEdit() const { return units_; }
  QSpinBox* stepSpin() const { return step_; }

 private:
  QWidget* sourceRow(QLineEdit* edit, const QString& title);

  CalibrationWizardState* state_;
  QLineEdit* left_edit_ = nullptr;
  QLineEdit* right_edit_ = nullptr;
  QComboBox* pattern_ = nullptr;
  QSpinBox* columns_ = nullptr;
  QSpinBox* rows_ = nullptr;
  QDoubleSpinBox* square_ = nullptr;
  QLineEdit* units_ = nullptr;
  QSpinBox* step_ = nullptr;
  QSpinBox* first_ = nullptr;
  QSpinBox* last_ = nullptr;
};

// Page 2: the board search in the background, the views found, a preview
// of the selected view's corners in both cameras, and the calibration options.
class CalibrationViewsPage : public QWizardPage {
  Q_OBJECT

 public:
  CalibrationViewsPage(CalibrationWizardState* state, QWidget* parent = nullptr);
  ~CalibrationViewsPage() override;

  void initializePage() override;
  // Stops the search and waits for it (Back, and before the page goes).
  void cleanupPage() override;
  bool isComplete() const override;
  bool validatePage() override;

  bool isSearching() const;
  QTableWidget* viewTable() const { return table_; }
  QLabel* statusLabel() const { return status_; }
  QPushButton* cancelButton() const { return cancel_; }
  AnnotatedImageWidget* preview(int camera) const { return camera == 0 ? left_ : right_; }
  QComboBox* worldCombo() const { return world_; }
  // The number of views that are included and show the board in both cameras.
  int usableViewCount() const;

 signals:
  void searchFinished();

 private:
  void searchDone(RunStatus status, const QString& error);
  void fillTable();
  void showView(int row);
  void updateStatus();

  CalibrationWizardState* state_;
  BackgroundTask* task_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QTableWidget* table_ = nullptr;
  AnnotatedImageWidget* left_ = nullptr;
  AnnotatedImageWidget* right_ = nullptr;
  QComboBox* world_ = nullptr;
  QCheckBox* floor_ = nullptr;
  QDoubleSpinBox* outlier_factor_ = nullptr;
  QSpinBox* min_views_ = nullptr;
  QCheckBox* fit_k3_ = nullptr;
  QString error_;
  bool searched_ = false;
};

// Page 3: the calibration in the background, then its report and where to save.
class CalibrationReportPage : public QWizardPage {
  Q_OBJECT

 public:
  CalibrationReportPage(CalibrationWizardState* state, QWidget* parent = nullptr);
  ~CalibrationReportPage() override;

  void initializePage() override;
  // Stops the calibration and waits for it (Back, and before the page goes).
  void cleanupPage() override;
  bool isComplete() const override;

  bool isCalibrating() const;
  QLabel* summaryLabel() const { return summary_; }
  QTableWidget* viewTable() const { return table_; }
  QWidget* chartView() const { return chart_view_; }
  QLineEdit* pathEdit() const { return path_; }
  QCheckBox* useInProjectCheck() const { return use_in_project_; }
  // Why the rig is not used in the project (it does not fit); hidden when it fits.
  QLabel* projectFitLabel() const { return project_fit_; }
  QPushButton* scaleCheckButton() const { return scale_button_; }
  // Bars in the per-view chart (three per view: left, right, stereo).
  int chartBarCount() const;

 signals:
  void calibrationFinished(bool succeeded);

 public slots:
  // "Use it in the current project" and its note, from the rig and the
  // project (again after the project's images changed).
  void updateProjectFit();

 private:
  void calibrationDone(RunStatus status, const QString& error);
  void showReport();

  CalibrationWizardState* state_;
  BackgroundTask* task_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QWidget* chart_view_ = nullptr;
  QLineEdit* path_ = nullptr;
  QCheckBox* use_in_project_ = nullptr;
  QLabel* project_fit_ = nullptr;
  QPushButton* scale_button_ = nullptr;
  std::optional<StereoCalibrationResult> pending_;
  QString error_;
};

// The scale check: two points clicked in both images of one view, and their
// true distance; the triangulated distance and its error.
class ScaleCheckDialog : public QDialog {
  Q_OBJECT

 public:
  ScaleCheckDialog(const CalibrationWizardState* state, QWidget* parent = nullptr);

  AnnotatedImageWidget* picker(int camera) const { return camera == 0 ? left_ : right_; }
  QComboBox* viewCombo() const { return view_; }
  QDoubleSpinBox* lengthSpin() const { return length_; }
  QLabel* resultLabel() const { return result_; }
  // Sets point 0 (A) or 1 (B) of a camera, as a click does.
  void setPoint(int camera, int point, const QPointF& pixel);

 private:
  void showView(int index);
  void picked(int camera, const QPointF& pixel);
  void updateMarkers();
  void measure();

  const CalibrationWizardState* state_;
  QComboBox* view_ = nullptr;
  AnnotatedImageWidget* left_ = nullptr;
  AnnotatedImageWidget* right_ = nullptr;
  QDoubleSpinBox* length_ = nullptr;
  QLabel* result_ = nullptr;
  QPushButton* measure_ = nullptr;
  std::optional<QPointF> points_[2][2];  // [camera][A or B]
};

}  // namespace swarmtrack
