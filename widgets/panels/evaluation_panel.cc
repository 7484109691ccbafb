#include "widgets/panels/evaluation_panel.h"

#include "core/base/error.h"
#include "widgets/document/document.h"
#include "widgets/document/error_text.h"
#include "widgets/document/local_path.h"
#include "widgets/tasks/background_recompute.h"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

namespace swarmtrack {
namespace {

// Evaluation is cheaper than the queue but still linear in the points.
constexpr int kEvaluateDelayMs = 400;

QString Percent(double ratio) { return QString::number(100.0 * ratio, 'f', 1) + " %"; }

// Green for a track that is right, amber for one that is mostly right
// (a duplicate, a few stray points), red for a switch or a ghost.
QColor OutcomeColor(const TrackDiagnosis& d) {
  switch (d.fault) {
    case TrackFault::kNone:
      return d.verdict == TrackVerdict::kComplete ? QColor(30, 130, 60) : QColor();
    case TrackFault::kDuplicate:
    case TrackFault::kStray:
      return QColor(180, 100, 0);
    case TrackFault::kSwitch:
    case TrackFault::kGhost:
      return QColor(190, 40, 40);
  }
  return {};
}

// From right to wrong: complete, incomplete, duplicate, stray, switch, ghost.
int OutcomeRank(const TrackDiagnosis& d) {
  switch (d.fault) {
    case TrackFault::kNone:
      return d.verdict == TrackVerdict::kComplete ? 0 : 1;
    case TrackFault::kDuplicate:
      return 2;
    case TrackFault::kStray:
      return 3;
    case TrackFault::kSwitch:
      return 4;
    case TrackFault::kGhost:
      return 5;
  }
  return 6;
}

QString Id(const std::optional<TrackId>& id) { return id ? QString::number(*id) : QString("?"); }
QString Frame(const std::optional<FrameIndex>& frame) {
  return frame ? QString::number(*frame) : QString("?");
}

}  // namespace

QString TrackVerdictText(TrackVerdict verdict) {
  switch (verdict) {
    case TrackVerdict::kComplete:
      return TrackDiagnosisModel::tr("Complete");
    case TrackVerdict::kCorrect:
      return TrackDiagnosisModel::tr("Correct");
    case TrackVerdict::kDuplicate:
      return TrackDiagnosisModel::tr("Duplicate");
    case TrackVerdict::kFalse:
      return TrackDiagnosisModel::tr("False");
  }
  return {};
}

QString TrackOutcomeText(const TrackDiagnosis& d) {
  switch (d.fault) {
    case TrackFault::kNone:
      if (d.verdict == TrackVerdict::kComplete)
        return TrackDiagnosisModel::tr("Follows one object throughout");
      return TrackDiagnosisModel::tr("Incomplete: covers %1 of %2 frames")
          .arg(d.length)
          .arg(d.truth_length);
    case TrackFault::kDuplicate:
      return TrackDiagnosisModel::tr("Duplicate of track %1").arg(Id(d.duplicate_of));
    case TrackFault::kSwitch:
      return TrackDiagnosisModel::tr("Switches objects at frame %1").arg(Frame(d.fault_frame));
    case TrackFault::kStray:
      return TrackDiagnosisModel::tr("Strays from its object on %n frame(s), first at frame %1",
                                     nullptr, static_cast<int>(d.stray_frames))
          .arg(Frame(d.fault_frame));
    case TrackFault::kGhost:
      return TrackDiagnosisModel::tr("Ghost: no object");
  }
  return {};
}

QString TrackOutcomeDetails(const TrackDiagnosis& d) {
  QString what;
  switch (d.fault) {
    case TrackFault::kNone:
      what = d.verdict == TrackVerdict::kComplete
                 ? TrackDiagnosisModel::tr(
                       "Track %1 follows object %2 on every frame, from the object's first "
                       "frame to its last.")
                       .arg(d.track_id)
                       .arg(Id(d.truth_id))
                 : TrackDiagnosisModel::tr(
                       "Track %1 follows object %2 on every frame it has, but has only %3 of "
                       "the object's %4 frames: the rest is missing or in other tracks.")
                       .arg(d.track_id)
                       .arg(Id(d.truth_id))
                       .arg(d.length)
                       .arg(d.truth_length);
      break;
    case TrackFault::kDuplicate:
      what = TrackDiagnosisModel::tr(
                 "Track %1 follows object %2, but from frame %3 on, those frames of the "
                 "object already belong to track %4.")
                 .arg(d.track_id)
                 .arg(Id(d.truth_id))
                 .arg(Frame(d.fault_frame))
                 .arg(Id(d.duplicate_of));
      break;
    case TrackFault::kSwitch:
      what = TrackDiagnosisModel::tr(
                 "Track %1 follows object %2, then object %3 from frame %4 (%n change(s) of "
                 "object in all).",
                 nullptr, d.switches)
                 .arg(d.track_id)
                 .arg(Id(d.switch_from))
                 .arg(Id(d.switch_to))
                 .arg(Frame(d.fault_frame));
      break;
    case TrackFault::kStray:
      what = TrackDiagnosisModel::tr(
                 "Track %1 is on object %2 on %3 of its %4 frames. On %n frame(s), first at "
                 "frame %5, it is near no object: a wrong point there, often a wrong stereo "
                 "pairing.",
                 nullptr, static_cast<int>(d.stray_frames))
                 .arg(d.track_id)
                 .arg(Id(d.truth_id))
                 .arg(d.matched_frames)
                 .arg(d.length)
                 .arg(Frame(d.fault_frame));
      break;
    case TrackFault::kGhost:
      what = TrackDiagnosisModel::tr(
                 "Track %1 is near no object of the ground truth on any of its frames: it "
                 "follows something that is not there.")
                 .arg(d.track_id);
      break;
  }
  QString verdict;
  switch (d.verdict) {
    case TrackVerdict::kComplete:
      verdict = TrackDiagnosisModel::tr(
          "Paper's verdict: Complete (correct, and on exactly its object's frames).");
      break;
    case TrackVerdict::kCorrect:
      verdict = TrackDiagnosisModel::tr(
          "Paper's verdict: Correct (within kappa of one object on every frame), not complete.");
      break;
    case TrackVerdict::kDuplicate:
      verdict = TrackDiagnosisModel::tr(
          "Paper's verdict: Duplicate (each frame of an object counts for one track only), "
          "scored as false.");
      break;
    case TrackVerdict::kFalse:
      verdict = TrackDiagnosisModel::tr(
          "Paper's verdict: False (not within kappa of one object on every frame), however "
          "many frames are right.");
      break;
  }
  QString text = what + "\n" + verdict;
  if (d.fault_frame)
    text += "\n" + TrackDiagnosisModel::tr("Click to go to frame %1.").arg(*d.fault_frame);
  return text;
}

DisplayDistance DisplayUnitOf(const QString& unit) {
  // Matches are within kappa, a few object sizes: metres would read 0.000415.
  if (unit == QLatin1String("m")) return {1000.0, QStringLiteral("mm")};
  return {1.0, unit};
}

QString FormatDistance(double value, const DisplayDistance& unit) {
  const double shown = unit.scale * value;
  const int decimals = std::abs(shown) < 10 ? 2 : std::abs(shown) < 100 ? 1 : 0;
  const QString number = QString::number(shown, 'f', decimals);
  return unit.unit.isEmpty() ? number : number + ' ' + unit.unit;
}

// --- TrackDiagnosisModel ------------------------------------------------------

TrackDiagnosisModel::TrackDiagnosisModel(QObject* parent) : QAbstractTableModel(parent) {}

int TrackDiagnosisModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(diagnoses_.size());
}

int TrackDiagnosisModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant TrackDiagnosisModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const TrackDiagnosis& d = diagnoses_[index.row()];
  switch (role) {
    case kTrackIdRole:
      return QVariant::fromValue<qlonglong>(d.track_id);
    case kJumpFrameRole:
      return d.fault_frame ? *d.fault_frame : first_frames_[index.row()];
    case kHasErrorRole:
      return d.fault_frame.has_value();
    case Qt::DisplayRole:
    case kSortRole:
      switch (index.column()) {
        case kTrack:
          return QVariant::fromValue<qlonglong>(d.track_id);
        case kOutcome:
          if (role == kSortRole) return OutcomeRank(d);
          return TrackOutcomeText(d);
        case kTruth:
          if (!d.truth_id) return role == kSortRole ? QVariant(-1) : QVariant(tr("none"));
          return QVariant::fromValue<qlonglong>(*d.truth_id);
        case kMatched:
          if (role == kSortRole) {
            return d.length > 0 ? static_cast<double>(d.matched_frames) / d.length : 0.0;
          }
          return tr("%1 / %2").arg(d.matched_frames).arg(d.length);
        case kFirstError:
          if (!d.fault_frame) return role == kSortRole ? QVariant(-1) : QVariant(QString());
          return *d.fault_frame;
        case kMeanDistance:
          if (role == kSortRole) return d.mean_distance;
          if (d.matched_frames == 0) return QString();
          return FormatDistance(d.mean_distance, {unit_.scale, QString()});
      }
      return {};
    case Qt::ForegroundRole:
      if (index.column() == kOutcome) {
        const QColor color = OutcomeColor(d);
        if (color.isValid()) return color;
      }
      return {};
    case Qt::TextAlignmentRole:
      if (index.column() != kOutcome) return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
      return {};
    case Qt::ToolTipRole:
      return TrackOutcomeDetails(d);
  }
  return {};
}

QVariant TrackDiagnosisModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case kTrack:
        return tr("Track");
      case kOutcome:
        return tr("What it does");
      case kTruth:
        return tr("Object");
      case kMatched:
        return tr("Matched");
      case kFirstError:
        return tr("First error");
      case kMeanDistance:
        return unit_.unit.isEmpty() ? tr("Mean dist.") : tr("Mean dist. (%1)").arg(unit_.unit);
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case kOutcome:
        return tr(
            "What the track does against the ground truth, whose tracks are the objects. "
            "Hover over a row for details and the paper's verdict: Correct means within "
            "kappa of one object on every frame, Complete also on exactly that object's "
            "frames; any other track is False, or Duplicate when another track already "
            "holds those frames.");
      case kTruth:
        return tr(
            "The ground-truth object (track) it follows; for a track with errors, the one it "
            "is close to on most frames");
      case kMatched:
        return tr("Frames within kappa of that object / frames of the track");
      case kMeanDistance:
        return tr("Mean distance to the object over the matched frames");
      case kFirstError:
        return tr(
            "Where the track goes wrong: the frame of its first switch, its first point near "
            "no object, or the first frame another track already holds");
    }
  }
  return {};
}

void TrackDiagnosisModel::setDiagnoses(std::vector<TrackDiagnosis> diagnoses,
                                       std::vector<FrameIndex> first_frames,
                                       const DisplayDistance& distance_unit) {
  beginResetModel();
  diagnoses_ = std::move(diagnoses);
  first_frames_ = std::move(first_frames);
  first_frames_.resize(diagnoses_.size(), 0);
  unit_ = distance_unit;
  endResetModel();
  emit headerDataChanged(Qt::Horizontal, kMeanDistance, kMeanDistance);
}

int TrackDiagnosisModel::rowOf(TrackId id) const {
  const auto it =
      std::lower_bound(diagnoses_.begin(), diagnoses_.end(), id,
                       [](const TrackDiagnosis& d, TrackId value) { return d.track_id < value; });
  return it != diagnoses_.end() && it->track_id == id ? static_cast<int>(it - diagnoses_.begin())
                                                      : -1;
}

// --- EvaluationPanel ----------------------------------------------------------

struct EvaluationPanel::Computed {
  EvaluationResult result;
  std::vector<FrameIndex> first_frames;  // of each track, in the diagnoses' order (by id)
};

EvaluationPanel::EvaluationPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  truth_label_ = new QLabel(this);
  truth_label_->setObjectName("EvaluationTruthLabel");
  truth_label_->setWordWrap(true);
  auto* load = new QPushButton(tr("Load Ground Truth..."), this);
  load->setObjectName("LoadGroundTruthButton");
  connect(load, &QPushButton::clicked, this, &EvaluationPanel::browseGroundTruth);
  auto* truth_row = new QHBoxLayout;
  truth_row->addWidget(truth_label_, 1);
  truth_row->addWidget(load);

  space_ = new QComboBox(this);
  space_->setObjectName("EvaluationSpace");
  space_->addItem(tr("Automatic"));
  space_->addItem(tr("World (3D)"));
  space_->addItem(tr("Images (2D)"));
  space_->setToolTip(
      tr("Where distances are measured; automatic uses 3D when every point has a position"));
  kappa_ = new QDoubleSpinBox(this);
  kappa_->setObjectName("EvaluationKappa");
  kappa_->setRange(0, 1e6);
  kappa_->setDecimals(4);
  kappa_->setSingleStep(0.005);
  kappa_->setKeyboardTracking(false);
  kappa_->setValue(options_.kappa);
  kappa_->setToolTip(tr("A track point within this 3D distance of a truth point matches it"));
  kappa_px_ = new QDoubleSpinBox(this);
  kappa_px_->setObjectName("EvaluationKappaPx");
  kappa_px_->setRange(0, 1e5);
  kappa_px_->setDecimals(1);
  kappa_px_->setSuffix(tr(" px"));
  kappa_px_->setKeyboardTracking(false);
  kappa_px_->setValue(options_.kappa_px);
  kappa_px_->setToolTip(tr("The match threshold in both images, for image space"));
  auto* options_row = new QHBoxLayout;
  options_row->addWidget(new QLabel(tr("Space:"), this));
  options_row->addWidget(space_);
  options_row->addWidget(new QLabel(tr("kappa:"), this));
  options_row->addWidget(kappa_);
  options_row->addWidget(kappa_px_);
  options_row->addStretch(1);
  connect(space_, &QComboBox::currentIndexChanged, this, &EvaluationPanel::optionsFromEditors);
  connect(kappa_, &QDoubleSpinBox::valueChanged, this, &EvaluationPanel::optionsFromEditors);
  connect(kappa_px_, &QDoubleSpinBox::valueChanged, this, &EvaluationPanel::optionsFromEditors);
  problems_label_ = new QLabel(this);
  problems_label_->setObjectName("EvaluationOptionsProblems");
  problems_label_->setWordWrap(true);
  problems_label_->setStyleSheet("color: #c0392b");
  problems_label_->hide();

  counts_label_ = new QLabel(this);
  counts_label_->setObjectName("EvaluationCounts");
  counts_label_->setWordWrap(true);

  errors_only_ = new QCheckBox(tr("Only tracks with errors"), this);
  errors_only_->setObjectName("EvaluationErrorsOnly");
  model_ = new TrackDiagnosisModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(TrackDiagnosisModel::kSortRole);
  proxy_->setFilterRole(TrackDiagnosisModel::kHasErrorRole);
  proxy_->setFilterKeyColumn(0);
  connect(errors_only_, &QCheckBox::toggled, this, [this](bool on) {
    proxy_->setFilterFixedString(on ? QVariant(true).toString() : QString());
  });

  table_ = new QTableView(this);
  table_->setObjectName("EvaluationTable");
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(TrackDiagnosisModel::kTrack, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  // The figures keep their width; the words take the rest and are elided when
  // the dock is narrow (the row's tooltip has them in full).
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(TrackDiagnosisModel::kOutcome,
                                                   QHeaderView::Stretch);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->setTextElideMode(Qt::ElideRight);
  connect(table_, &QAbstractItemView::clicked, this, &EvaluationPanel::jumpTo);
  connect(table_, &QAbstractItemView::activated, this, &EvaluationPanel::jumpTo);

  status_label_ = new QLabel(this);
  status_label_->setObjectName("EvaluationStatusLabel");
  status_label_->setWordWrap(true);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addLayout(truth_row);
  layout->addLayout(options_row);
  layout->addWidget(problems_label_);
  layout->addWidget(createMetricTiles());
  layout->addWidget(counts_label_);
  layout->addWidget(errors_only_);
  layout->addWidget(table_, 1);
  layout->addWidget(status_label_);

  recompute_ = new BackgroundRecompute(
      [this]() -> BackgroundTask::Work {
        if (!isVisible()) {
          dirty_ = true;  // evaluated when shown
          return {};
        }
        dirty_ = false;
        if (document_->groundTruth().empty()) {
          clearResult(tr("No ground truth: load one to evaluate the tracks."));
          return {};
        }
        if (document_->tracks().empty()) {
          clearResult(tr("No tracks to evaluate."));
          return {};
        }
        if (!truth_snapshot_)
          truth_snapshot_ = std::make_shared<const TrackSet>(document_->groundTruth());
        auto tracks = std::make_shared<const TrackSet>(document_->tracks());
        auto result = std::make_shared<Computed>();
        pending_ = result;
        timer_.start();
        status_label_->setText(tr("Evaluating..."));
        return [truth = truth_snapshot_, tracks, options = options_, automatic = automatic_space_,
                result](const ProgressCallback&, const StopToken& stop) mutable {
          EvaluationOptions used = options;
          if (automatic) used.space = ChooseEvaluationSpace(*truth, *tracks);
          result->result = Evaluate(*truth, *tracks, used);
          for (const Track& track : tracks->tracks()) {
            result->first_frames.push_back(track.empty() ? 0 : track.FirstFrame());
          }
          tracks.reset();  // free the copy here, not in the GUI thread
          return stop.StopRequested() ? RunStatus::kCancelled : RunStatus::kSuccess;
        };
      },
      kEvaluateDelayMs, this);
  connect(recompute_, &BackgroundRecompute::finished, this,
          [this](RunStatus status, const QString& error) {
            if (status == RunStatus::kSuccess) {
              result_ = std::move(pending_->result);
              std::vector<FrameIndex> first_frames = std::move(pending_->first_frames);
              pending_.reset();
              showResult(std::move(first_frames));
            } else if (status == RunStatus::kFailed) {
              clearResult(tr("Could not evaluate: %1").arg(error));
            }
          });

  connect(document_, &Document::tracksChanged, this, &EvaluationPanel::changed);
  connect(document_, &Document::tracksEdited, this, &EvaluationPanel::changed);
  connect(document_, &Document::groundTruthChanged, this, [this] {
    truth_snapshot_.reset();
    truth_file_.clear();
    updateTruthLabel();
    changed();
  });
  connect(document_, &Document::rigChanged, this, &EvaluationPanel::updateTruthLabel);
  // Another project: the previous one's scores go at once, not only once the
  // panel evaluates again.
  connect(document_, &Document::contentsReplaced, this, [this] {
    clearResult(QString());
    changed();
  });
  updateTruthLabel();
  clearResult(QString());
}

QWidget* EvaluationPanel::createMetricTiles() {
  struct Tile {
    const char* key;
    QString name;
    QString tip;
    bool large;
  };
  const Tile tiles[] = {
      {"CT", tr("CT"),
       tr("Correctness (CT): the share of the ground truth's frames that correct tracks hold "
          "(L_c / L_g). A track is correct when it stays within kappa of one object on every "
          "frame."),
       true},
      {"CP", tr("CP"),
       tr("Completeness (CP): the share of objects followed by one complete track, that is "
          "a correct track on exactly the object's frames (n_c / n_g)."),
       true},
      {"PR", tr("PR"),
       tr("Precision (PR): the share of all track frames that belong to correct tracks "
          "(L_c / L_r). Switches, stray points, duplicates and ghosts lower it."),
       true},
      {"MOTA", tr("MOTA"),
       tr("Multiple-object tracking accuracy (CLEAR-MOT): 1 - (missed object points + track "
          "points on no object + identity switches) / object points. 100 % is perfect; it "
          "can drop below 0."),
       true},
      {"IDF1", tr("IDF1"),
       tr("Identity F1: how much of the time each object keeps one track, after the best "
          "one-to-one pairing of tracks and objects (2 IDTP / (L_g + L_r))."),
       true},
      {"IDSW", tr("ID switches"),
       tr("Identity switches: an object followed by another track than at its last match"), false},
      {"FRAG", tr("Fragments"),
       tr("Fragmentations: an object that was followed, lost, then followed again"), false},
      {"FP", tr("False pos."), tr("False positives: track points near no object"), false},
      {"FN", tr("Misses"), tr("Misses (false negatives): object points near no track"), false},
      {"MOTP", tr("MOTP"),
       tr("Multiple-object tracking precision (CLEAR-MOT): the mean distance between the "
          "matched track points and their objects; lower is better, at most kappa."),
       false},
  };
  auto* box = new QWidget(this);
  box->setObjectName("EvaluationMetrics");
  auto* grid = new QGridLayout(box);
  grid->setContentsMargins(0, 4, 0, 4);
  grid->setHorizontalSpacing(12);
  grid->setVerticalSpacing(0);
  QFont large_font = font();
  large_font.setPointSizeF(large_font.pointSizeF() * 1.6);
  large_font.setBold(true);
  QFont small_font = font();
  small_font.setBold(true);
  int large_column = 0, small_column = 0;
  for (const Tile& tile : tiles) {
    auto* name = new QLabel(tile.name, box);
    auto* value = new QLabel(QStringLiteral("\u2013"), box);
    value->setObjectName(QStringLiteral("Metric%1").arg(tile.key));
    value->setFont(tile.large ? large_font : small_font);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    name->setToolTip(tile.tip);
    value->setToolTip(tile.tip);
    const int row = tile.large ? 0 : 2;
    const int column = tile.large ? large_column++ : small_column++;
    grid->addWidget(name, row, column);
    grid->addWidget(value, row + 1, column);
    metrics_.insert(tile.key, value);
  }
  grid->setRowMinimumHeight(2, fontMetrics().height() + 6);
  grid->setColumnStretch(5, 1);
  return box;
}

void EvaluationPanel::optionsFromEditors() {
  EvaluationOptions options = options_;
  const int space = space_->currentIndex();
  if (space == 1) options.space = EvaluationSpace::kWorld;
  if (space == 2) options.space = EvaluationSpace::kImage;
  options.kappa = kappa_->value();
  options.kappa_px = kappa_px_->value();
  setOptions(options, space == 0);
}

std::vector<std::string> EvaluationPanel::setOptions(const EvaluationOptions& options,
                                                     bool automatic_space) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    QStringList lines;
    for (const std::string& problem : problems) lines << QString::fromStdString(problem);
    problems_label_->setText(
        tr("The figures keep the last valid options: %1").arg(lines.join("; ")));
    problems_label_->show();
    return problems;
  }
  problems_label_->hide();
  options_ = options;
  automatic_space_ = automatic_space;
  {
    const QSignalBlocker block_space(space_), block_kappa(kappa_), block_px(kappa_px_);
    space_->setCurrentIndex(automatic_space ? 0 : options.space == EvaluationSpace::kWorld ? 1 : 2);
    kappa_->setValue(options.kappa);
    kappa_px_->setValue(options.kappa_px);
  }
  changed();
  return problems;
}

bool EvaluationPanel::isEvaluating() const { return recompute_->isBusy(); }

QString EvaluationPanel::metricText(const QString& key) const {
  const QLabel* label = metrics_.value(key);
  return label ? label->text() : QString();
}

void EvaluationPanel::evaluate() { recompute_->runNow(); }

void EvaluationPanel::changed() { recompute_->schedule(); }

void EvaluationPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (dirty_) recompute_->runNow();
}

bool EvaluationPanel::loadGroundTruth(const QString& path) {
  TrackSet truth;
  try {
    truth = ReadTracksForEvaluation(LocalPath(path));
  } catch (const std::exception& error) {
    const QString problem = ErrorText(error, path);
    status_label_->setText(tr("Could not load the ground truth: %1").arg(problem));
    // Window-modal and non-blocking, like the main window's errors.
    auto* box = new QMessageBox(QMessageBox::Critical, tr("Could not load the ground truth"),
                                tr("Could not load the ground truth from\n%1\n\n%2\n\nNothing was "
                                   "changed.")
                                    .arg(QFileInfo(path).fileName(), problem),
                                QMessageBox::Ok, this);
    box->setObjectName("ErrorDialog");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    box->open();
    return false;
  }
  document_->loadGroundTruth(std::move(truth));
  truth_file_ = QFileInfo(path).fileName();
  updateTruthLabel();
  return true;
}

void EvaluationPanel::browseGroundTruth() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load Ground Truth"), {},
                                                    tr("Tracks CSV (*.csv);;All (*)"));
  if (!path.isEmpty()) loadGroundTruth(path);
}

void EvaluationPanel::updateTruthLabel() {
  const TrackSet& truth = document_->groundTruth();
  if (truth.empty()) {
    truth_label_->setText(tr("Ground truth: none"));
  } else if (truth_file_.isEmpty()) {
    truth_label_->setText(tr("Ground truth: %n track(s)", nullptr, static_cast<int>(truth.size())));
  } else {
    truth_label_->setText(
        tr("Ground truth: %n track(s) from %1", nullptr, static_cast<int>(truth.size()))
            .arg(truth_file_));
  }
  const QString units =
      document_->rig() ? QString(" ") + QString::fromStdString(document_->rig()->units) : QString();
  kappa_->setSuffix(units);
}

void EvaluationPanel::clearResult(const QString& status) {
  result_.reset();
  for (QLabel* label : metrics_) label->setText(QStringLiteral("\u2013"));
  counts_label_->clear();
  model_->setDiagnoses({}, {}, {});
  status_label_->setText(status);
  emit evaluated();
}

void EvaluationPanel::showResult(std::vector<FrameIndex> first_frames) {
  const EvaluationResult& r = *result_;
  metrics_["CT"]->setText(Percent(r.ct));
  metrics_["CP"]->setText(Percent(r.cp));
  metrics_["PR"]->setText(Percent(r.pr));
  metrics_["MOTA"]->setText(Percent(r.mota));
  metrics_["IDF1"]->setText(Percent(r.idf1));
  metrics_["IDSW"]->setText(QString::number(r.id_switches));
  metrics_["FRAG"]->setText(QString::number(r.fragmentations));
  metrics_["FP"]->setText(QString::number(r.false_positives));
  metrics_["FN"]->setText(QString::number(r.misses));
  const bool world = r.space == EvaluationSpace::kWorld;
  const DisplayDistance unit = DisplayUnitOf(
      world ? (document_->rig() ? QString::fromStdString(document_->rig()->units) : QString())
            : tr("px"));
  metrics_["MOTP"]->setText(FormatDistance(r.motp, unit));
  int errors = 0, ghosts = 0;
  for (const TrackDiagnosis& d : r.diagnoses) {
    if (d.fault == TrackFault::kSwitch || d.fault == TrackFault::kStray) ++errors;
    if (d.fault == TrackFault::kGhost) ++ghosts;
  }
  counts_label_->setText(
      tr("%n track(s). On one object throughout: %1 \u00b7 on part of one: %2 \u00b7 "
         "duplicates: %3 \u00b7 switches or stray points: %4 \u00b7 ghosts: %5. Objects in the "
         "ground truth: %6.",
         nullptr, static_cast<int>(r.tracks))
          .arg(r.complete_tracks)
          .arg(r.correct_tracks - r.complete_tracks)
          .arg(r.duplicate_tracks)
          .arg(errors)
          .arg(ghosts)
          .arg(r.truth_tracks));
  counts_label_->setToolTip(
      tr("In the paper's terms: %1 complete, %2 correct but not complete, %3 duplicate and "
         "%4 false tracks.")
          .arg(r.complete_tracks)
          .arg(r.correct_tracks - r.complete_tracks)
          .arg(r.duplicate_tracks)
          .arg(r.false_tracks));
  model_->setDiagnoses(r.diagnoses, std::move(first_frames), unit);
  status_label_->setText(tr("Evaluated in %1 s, kappa %2 (%3). Click a track to see where it "
                            "goes wrong.")
                             .arg(timer_.elapsed() / 1000.0, 0, 'f', 2)
                             .arg(FormatDistance(r.kappa, unit))
                             .arg(world ? tr("3D") : tr("images")));
  emit evaluated();
}

void EvaluationPanel::jumpTo(const QModelIndex& index) {
  if (!index.isValid()) return;
  const TrackId id = index.data(TrackDiagnosisModel::kTrackIdRole).toLongLong();
  const FrameIndex frame = index.data(TrackDiagnosisModel::kJumpFrameRole).toInt();
  document_->setCurrentFrame(frame);
  document_->setSelection({id});
  document_->requestFocus({id});
}

}  // namespace swarmtrack
