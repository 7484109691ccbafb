#include "widgets/panels/review_queue_panel.h"

#include "widgets/document/document.h"
#include "widgets/panels/review_queue_model.h"
#include "widgets/tasks/background_recompute.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QScopedValueRollback>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <optional>
#include <utility>

namespace swarmtrack {
namespace {

// Long enough to merge a burst of edits (a drag, repeated undo) into one build.
constexpr int kRebuildDelayMs = 300;

QDoubleSpinBox* MakeSpinBox(QWidget* parent, double maximum, int decimals, double step) {
  auto* box = new QDoubleSpinBox(parent);
  // 0 is allowed here so that ReviewOptions::Validate() can name the problem.
  box->setRange(0, maximum);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);  // one rebuild per finished entry, not per key
  return box;
}

}  // namespace

ReviewQueuePanel::ReviewQueuePanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  model_ = new ReviewQueueModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(ReviewQueueModel::kSortRole);

  progress_label_ = new QLabel(this);
  progress_label_->setObjectName("ReviewProgressLabel");
  progress_bar_ = new QProgressBar(this);
  progress_bar_->setObjectName("ReviewProgressBar");
  progress_bar_->setMaximumHeight(fontMetrics().height() + 6);
  status_label_ = new QLabel(this);
  status_label_->setObjectName("ReviewStatusLabel");
  status_label_->setWordWrap(true);
  problems_label_ = new QLabel(this);
  problems_label_->setObjectName("ReviewOptionsProblems");
  problems_label_->setWordWrap(true);
  problems_label_->setStyleSheet("color: #c0392b");
  problems_label_->hide();

  auto* previous = new QToolButton(this);
  previous->setText(tr("\u25b2 Previous"));
  previous->setToolTip(tr("Previous suspicious place (Shift+N)"));
  connect(previous, &QToolButton::clicked, this, &ReviewQueuePanel::previous);
  auto* next = new QToolButton(this);
  next->setText(tr("\u25bc Next"));
  next->setToolTip(tr("Next suspicious place that is not yet reviewed (N)"));
  connect(next, &QToolButton::clicked, this, &ReviewQueuePanel::next);
  options_button_ = new QToolButton(this);
  options_button_->setObjectName("ReviewOptionsButton");
  options_button_->setText(tr("Thresholds"));
  options_button_->setCheckable(true);
  options_button_->setToolTip(tr("What counts as suspicious"));

  table_ = new QTableView(this);
  table_->setObjectName("ReviewQueueTable");
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(-1, Qt::AscendingOrder);  // rank order until the user sorts
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  // The reason wraps onto as many lines as it needs, so that a narrow dock
  // still shows all of it (its tooltip holds it too).
  table_->setWordWrap(true);
  table_->setTextElideMode(Qt::ElideRight);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setMinimumSectionSize(fontMetrics().height() + 4);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  QHeaderView* header = table_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  header->setSectionResizeMode(ReviewQueueModel::kReason, QHeaderView::Stretch);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(previous);
  buttons->addWidget(next);
  buttons->addStretch(1);
  buttons->addWidget(options_button_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(3);
  layout->addWidget(progress_label_);
  layout->addWidget(progress_bar_);
  layout->addLayout(buttons);
  options_box_ = createOptionsBox();
  options_box_->hide();
  layout->addWidget(options_box_);
  layout->addWidget(problems_label_);
  layout->addWidget(table_, 1);
  layout->addWidget(status_label_);
  connect(options_button_, &QToolButton::toggled, options_box_, &QWidget::setVisible);

  recompute_ = new BackgroundRecompute(
      [this]() -> BackgroundTask::Work {
        if (document_->tracks().empty()) {
          model_->setItems({}, verified_);
          updateProgress();
          status_label_->setText(tr("No tracks to review."));
          return {};
        }
        // Snapshots: the worker never reads the document, which edits change.
        auto tracks = std::make_shared<const TrackSet>(document_->tracks());
        std::shared_ptr<const StereoRig> rig;
        if (document_->rig()) rig = std::make_shared<const StereoRig>(*document_->rig());
        auto result = std::make_shared<std::vector<ReviewItem>>();
        pending_ = result;
        build_timer_.start();
        status_label_->setText(tr("Updating the queue..."));
        return [tracks, rig, options = options_, result](const ProgressCallback&,
                                                         const StopToken& stop) mutable {
          const RunStatus status =
              BuildReviewQueue(*tracks, rig.get(), options, stop, result.get());
          tracks.reset();  // free the copy here, not in the GUI thread
          return status;
        };
      },
      kRebuildDelayMs, this);
  connect(recompute_, &BackgroundRecompute::finished, this,
          [this](RunStatus status, const QString& error) {
            if (status == RunStatus::kSuccess) {
              buildFinished();
            } else if (status == RunStatus::kFailed) {
              status_label_->setText(tr("Could not build the queue: %1").arg(error));
            }
          });

  connect(table_, &QAbstractItemView::activated, this, &ReviewQueuePanel::jumpTo);
  connect(document_, &Document::tracksChanged, this, [this] {
    // A new track set (a load, a run's result): the review starts at the top.
    table_->setCurrentIndex({});
    resume_row_ = 0;
    recountVerified();
    recompute_->schedule();
  });
  connect(document_, &Document::tracksEdited, this, [this](const QSet<TrackId>& ids) {
    updateVerified(ids);
    recompute_->schedule();
  });
  connect(document_, &Document::rigChanged, this, [this] {
    optionsToEditors();  // the units of the world thresholds
    recompute_->schedule();
  });
  // Another project: the previous one's places go at once.
  connect(document_, &Document::contentsReplaced, this, [this] {
    model_->setItems({}, verified_);
    updateProgress();
  });
  recountVerified();
  recompute_->schedule();
}

QWidget* ReviewQueuePanel::createOptionsBox() {
  auto* box = new QWidget(this);
  box->setObjectName("ReviewOptionsBox");
  auto* form = new QFormLayout(box);
  form->setContentsMargins(0, 0, 0, 0);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  kinetic_model_ = new QComboBox(box);
  kinetic_model_->setObjectName("ReviewKineticModel");
  kinetic_model_->addItem(tr("Smooth motion"), static_cast<int>(ReviewKineticModel::kSmoothMotion));
  kinetic_model_->addItem(tr("Nearest neighbour"),
                          static_cast<int>(ReviewKineticModel::kNearestNeighbor));
  eps_k_ = MakeSpinBox(box, 1e6, 4, 0.01);
  eps_k_->setObjectName("ReviewEpsK");
  eps_k_px_ = MakeSpinBox(box, 1e5, 1, 1);
  close_distance_ = MakeSpinBox(box, 1e6, 4, 0.005);
  close_distance_->setObjectName("ReviewCloseDistance");
  close_distance_px_ = MakeSpinBox(box, 1e5, 1, 0.5);
  link_distance_ = MakeSpinBox(box, 1e6, 4, 0.01);
  link_distance_->setObjectName("ReviewLinkDistance");
  max_reprojection_px_ = MakeSpinBox(box, 1e5, 2, 0.5);
  border_margin_px_ = MakeSpinBox(box, 1e5, 1, 5);
  volume_margin_ = MakeSpinBox(box, 1e6, 4, 0.01);
  min_track_length_ = new QSpinBox(box);
  min_track_length_->setObjectName("ReviewMinTrackLength");
  min_track_length_->setRange(0, 1000000);
  min_track_length_->setKeyboardTracking(false);
  for (QDoubleSpinBox* px :
       {eps_k_px_, close_distance_px_, max_reprojection_px_, border_margin_px_}) {
    px->setSuffix(tr(" px"));
  }
  form->addRow(tr("Jump model:"), kinetic_model_);
  form->addRow(tr("Jump beyond (eps_k):"), eps_k_);
  form->addRow(tr("Jump in images:"), eps_k_px_);
  form->addRow(tr("Close approach within:"), close_distance_);
  form->addRow(tr("Close in images:"), close_distance_px_);
  form->addRow(tr("Broken track within:"), link_distance_);
  form->addRow(tr("Reprojection error over:"), max_reprojection_px_);
  form->addRow(tr("Expected near image border:"), border_margin_px_);
  form->addRow(tr("Expected near volume face:"), volume_margin_);
  form->addRow(tr("Short track below (points):"), min_track_length_);
  eps_k_->setToolTip(tr("A 3D deviation from the motion model larger than this is a jump"));
  close_distance_->setToolTip(
      tr("Two tracks closer than this in 3D at the same frame may have swapped"));
  link_distance_->setToolTip(
      tr("A track that starts soon after another ended, this close to where the ended one "
         "would be, continues it: one place for both"));
  border_margin_px_->setToolTip(
      tr("Tracks that start or end this close to an image border are expected"));
  volume_margin_->setToolTip(
      tr("Tracks that start or end this close to a face of the tracks' volume are expected"));
  optionsToEditors();
  for (QDoubleSpinBox* editor :
       {eps_k_, eps_k_px_, close_distance_, close_distance_px_, link_distance_,
        max_reprojection_px_, border_margin_px_, volume_margin_}) {
    connect(editor, &QDoubleSpinBox::valueChanged, this, &ReviewQueuePanel::optionsFromEditors);
  }
  connect(min_track_length_, &QSpinBox::valueChanged, this, &ReviewQueuePanel::optionsFromEditors);
  connect(kinetic_model_, &QComboBox::currentIndexChanged, this,
          &ReviewQueuePanel::optionsFromEditors);
  return box;
}

void ReviewQueuePanel::optionsToEditors() {
  if (!eps_k_) return;
  QScopedValueRollback<bool> guard(editing_options_, true);
  const QString units =
      document_->rig() ? QString(" ") + QString::fromStdString(document_->rig()->units) : QString();
  for (QDoubleSpinBox* world : {eps_k_, close_distance_, link_distance_, volume_margin_}) {
    world->setSuffix(units);
  }
  kinetic_model_->setCurrentIndex(
      kinetic_model_->findData(static_cast<int>(options_.kinetic_model)));
  eps_k_->setValue(options_.eps_k);
  eps_k_px_->setValue(options_.eps_k_px);
  close_distance_->setValue(options_.close_distance);
  close_distance_px_->setValue(options_.close_distance_px);
  link_distance_->setValue(options_.link_distance);
  max_reprojection_px_->setValue(options_.max_reprojection_px);
  border_margin_px_->setValue(options_.border_margin_px);
  volume_margin_->setValue(options_.volume_margin);
  min_track_length_->setValue(options_.min_track_length);
}

void ReviewQueuePanel::optionsFromEditors() {
  if (editing_options_) return;
  ReviewOptions options = options_;
  options.kinetic_model = static_cast<ReviewKineticModel>(kinetic_model_->currentData().toInt());
  options.eps_k = eps_k_->value();
  options.eps_k_px = eps_k_px_->value();
  options.close_distance = close_distance_->value();
  options.close_distance_px = close_distance_px_->value();
  options.link_distance = link_distance_->value();
  options.max_reprojection_px = max_reprojection_px_->value();
  options.border_margin_px = border_margin_px_->value();
  options.volume_margin = volume_margin_->value();
  options.min_track_length = min_track_length_->value();
  setOptions(options);
}

std::vector<std::string> ReviewQueuePanel::setOptions(const ReviewOptions& options) {
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) {
    QStringList lines;
    for (const std::string& problem : problems) lines << QString::fromStdString(problem);
    problems_label_->setText(tr("The queue keeps its last thresholds: %1").arg(lines.join("; ")));
    problems_label_->show();
    return problems;
  }
  problems_label_->hide();
  options_ = options;
  optionsToEditors();
  recompute_->schedule();
  return problems;
}

bool ReviewQueuePanel::isBuilding() const { return recompute_->isBusy(); }

int ReviewQueuePanel::remainingCount() const {
  return static_cast<int>(model_->items().size()) - model_->reviewedCount();
}

void ReviewQueuePanel::rebuild() { recompute_->runNow(); }

void ReviewQueuePanel::recountVerified() {
  verified_.clear();
  for (const Track& track : document_->tracks().tracks()) {
    if (IsTrackVerified(track)) verified_.insert(track.id);
  }
  model_->setVerified(verified_);
  updateProgress();
}

void ReviewQueuePanel::updateVerified(const QSet<TrackId>& ids) {
  for (TrackId id : ids) {
    const Track* track = document_->tracks().Find(id);
    if (track && IsTrackVerified(*track)) {
      verified_.insert(id);
    } else {
      verified_.erase(id);
    }
  }
  model_->setVerified(verified_);
  updateProgress();
}

void ReviewQueuePanel::updateProgress() {
  const int tracks = static_cast<int>(document_->tracks().size());
  const int items = static_cast<int>(model_->items().size());
  progress_label_->setText(
      tr("Verified %1 of %n track(s)  \u00b7  %2 of %3 place(s) left", nullptr, tracks)
          .arg(verified_.size())
          .arg(remainingCount())
          .arg(items));
  progress_bar_->setRange(0, std::max(items, 1));
  progress_bar_->setValue(model_->reviewedCount());
  progress_bar_->setFormat(
      items == 0 ? tr("No places to review")
                 : tr("%1 of %2 places reviewed").arg(model_->reviewedCount()).arg(items));
}

void ReviewQueuePanel::buildFinished() {
  // Keep the user's place: the same item if it survived, else the gap it left.
  const QModelIndex current = table_->currentIndex();
  std::optional<ReviewItem> current_item;
  if (current.isValid()) {
    current_item = model_->item(current.data(ReviewQueueModel::kRankRole).toInt());
    resume_row_ = current.row();
  }
  model_->setItems(std::move(*pending_), verified_);
  pending_.reset();
  if (current_item) {
    const int rank = model_->rankOf(*current_item);
    if (rank >= 0) {
      const QModelIndex index = proxy_->mapFromSource(model_->index(rank, 0));
      table_->setCurrentIndex(index);
      table_->scrollTo(index);
    }
  }
  updateProgress();
  const int items = static_cast<int>(model_->items().size());
  status_label_->setText(tr("%n suspicious place(s), found in %1 s", nullptr, items)
                             .arg(build_timer_.elapsed() / 1000.0, 0, 'f', 2));
  emit queueBuilt(items);
}

bool ReviewQueuePanel::next() { return step(+1); }

bool ReviewQueuePanel::previous() { return step(-1); }

bool ReviewQueuePanel::step(int direction) {
  const int rows = proxy_->rowCount();
  if (rows == 0) {
    status_label_->setText(isBuilding() ? tr("The queue is being built...")
                                        : tr("The queue is empty."));
    return false;
  }
  int row;
  if (table_->currentIndex().isValid()) {
    row = table_->currentIndex().row();
  } else {
    // Without a current item, continue from where the last one was.
    row = direction > 0 ? resume_row_ - 1 : resume_row_;
  }
  for (int k = 0; k < rows; ++k) {
    row = ((row + direction) % rows + rows) % rows;
    const QModelIndex index = proxy_->index(row, 0);
    if (index.data(ReviewQueueModel::kReviewedRole).toBool()) continue;
    jumpTo(index);
    return true;
  }
  status_label_->setText(tr("Every place in the queue is reviewed."));
  return false;
}

void ReviewQueuePanel::jumpTo(const QModelIndex& index) {
  if (!index.isValid()) return;
  const QModelIndex first = proxy_->index(index.row(), 0);
  table_->setCurrentIndex(first);
  table_->scrollTo(first);
  resume_row_ = first.row();
  const ReviewItem& item = model_->item(first.data(ReviewQueueModel::kRankRole).toInt());
  const QSet<TrackId> ids(item.track_ids.begin(), item.track_ids.end());
  document_->setCurrentFrame(item.frame);
  document_->setSelection(ids);
  document_->requestFocus(ids);
  status_label_->setText(tr("Place %1 of %2: %3")
                             .arg(first.row() + 1)
                             .arg(proxy_->rowCount())
                             .arg(ReviewReasonText(item)));
}

}  // namespace swarmtrack
