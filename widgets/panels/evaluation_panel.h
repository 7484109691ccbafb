#pragma once

#include "core/evaluation/evaluation.h"
#include "core/tracks/track_set.h"

#include <QAbstractTableModel>
#include <QElapsedTimer>
#include <QHash>
#include <QWidget>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QModelIndex;
class QSortFilterProxyModel;
class QTableView;

namespace swarmtrack {

class BackgroundRecompute;
class Document;

// Translated name of the paper's verdict (Complete, Correct, Duplicate, False).
QString TrackVerdictText(TrackVerdict verdict);
// What a track does, in words a biologist uses: "Follows one object
// throughout", "Switches objects at frame 25", "Ghost: no object", ...
QString TrackOutcomeText(const TrackDiagnosis& diagnosis);
// The outcome's details with the paper's verdict and what it means (a tooltip).
QString TrackOutcomeDetails(const TrackDiagnosis& diagnosis);

// A distance for display: metres become millimetres ("0.42 mm"), other
// units ("px", "mm", ...) stay; `unit` is the rig's or "px".
struct DisplayDistance {
  double scale = 1;  // display value = scale * value
  QString unit;
};
DisplayDistance DisplayUnitOf(const QString& unit);
// "0.42 mm": two decimals below 10, one below 100, none above.
QString FormatDistance(double value, const DisplayDistance& unit);

// One row per reconstructed track of an evaluation: what it does in words
// (its outcome, coloured by how bad), the object (truth) it follows, how
// many frames match, and its first error frame.
class TrackDiagnosisModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kTrack, kOutcome, kTruth, kMatched, kFirstError, kMeanDistance, kColumnCount };
  enum Role {
    kTrackIdRole = Qt::UserRole + 1,  // TrackId (qlonglong) of the row
    kJumpFrameRole,                   // int: where it goes wrong, else the track's first frame
    kHasErrorRole,                    // bool: the track has a first error frame
    kSortRole,                        // numeric or text value for sorting
  };

  explicit TrackDiagnosisModel(QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  // first_frames[i]: the first frame of diagnoses[i]'s track (the jump
  // target of a track without errors).
  void setDiagnoses(std::vector<TrackDiagnosis> diagnoses, std::vector<FrameIndex> first_frames,
                    const DisplayDistance& distance_unit);
  // The row of a track id, or -1.
  int rowOf(TrackId id) const;
  const TrackDiagnosis& diagnosis(int row) const { return diagnoses_[row]; }

 private:
  std::vector<TrackDiagnosis> diagnoses_;
  std::vector<FrameIndex> first_frames_;
  DisplayDistance unit_;
};

// The evaluation dock's content: the tracks scored against the document's
// ground truth (CT, CP, PR, MOTA, IDF1, ID switches, fragmentations, ...),
// recomputed in a worker thread shortly after each edit while the panel is
// shown, and one row per track with its match and first error frame.
// Clicking a row jumps there: current frame, selection and focus.
class EvaluationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EvaluationPanel(Document* document, QWidget* parent = nullptr);

  // Reads a ground-truth tracks CSV (strictly: unknown columns are refused)
  // into the document. On bad input shows the problem and changes nothing.
  bool loadGroundTruth(const QString& path);
  // Asks for a file, then loads it.
  void browseGroundTruth();

  // Valid options replace the current ones and re-evaluate; invalid ones
  // are refused with their problems shown. Returns the problems.
  // `automatic_space`: choose world or image space from the data.
  std::vector<std::string> setOptions(const EvaluationOptions& options, bool automatic_space);
  const EvaluationOptions& options() const { return options_; }

  // The last evaluation, or nullptr (no ground truth, no tracks, failed).
  const EvaluationResult* result() const { return result_ ? &*result_ : nullptr; }
  // The shown text of a figure: "CT", "CP", "PR", "MOTA", "IDF1", "MOTP",
  // "IDSW", "FRAG", "FP", "FN".
  QString metricText(const QString& key) const;
  bool isEvaluating() const;

  QTableView* tableView() const { return table_; }
  TrackDiagnosisModel* model() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  QCheckBox* errorsOnlyBox() const { return errors_only_; }
  QLabel* statusLabel() const { return status_label_; }

 public slots:
  // Re-evaluates now.
  void evaluate();
  // Jumps to a row's first error frame and selects and frames its track.
  void jumpTo(const QModelIndex& index);

 signals:
  // A fresh result is shown (or the result was cleared).
  void evaluated();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  QWidget* createMetricTiles();
  void optionsFromEditors();
  void showResult(std::vector<FrameIndex> first_frames);
  void clearResult(const QString& status);
  void updateTruthLabel();
  void changed();

  Document* document_;
  EvaluationOptions options_;
  bool automatic_space_ = true;
  QString truth_file_;  // the file loaded here, empty when loaded elsewhere
  std::shared_ptr<const TrackSet> truth_snapshot_;
  struct Computed;                     // a result and the first frame of each track
  std::shared_ptr<Computed> pending_;  // filled by the running evaluation
  std::optional<EvaluationResult> result_;
  bool dirty_ = true;  // data changed while the panel was hidden
  QElapsedTimer timer_;

  QLabel* truth_label_;
  QComboBox* space_;
  QDoubleSpinBox* kappa_;
  QDoubleSpinBox* kappa_px_;
  QLabel* problems_label_;
  QHash<QString, QLabel*> metrics_;
  QLabel* counts_label_;
  QCheckBox* errors_only_;
  TrackDiagnosisModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLabel* status_label_;
  BackgroundRecompute* recompute_;
};

}  // namespace swarmtrack
