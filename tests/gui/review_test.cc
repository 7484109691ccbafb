// Proofreading navigation and evaluation in the workspace, under X with real
// widgets: the review queue lists a planted break and close approach, N and
// Shift+N jump through it (frame, selection), verified tracks count as
// reviewed, thresholds are validated, a stale build is dropped, the GUI keeps
// running during a build, and the evaluation panel scores an induced ID
// switch and jumps to a track's first error.
#include "app/main_window.h"
#include "core/geometry/protocol_rig.h"
#include "core/pipeline/reconstruction_run.h"
#include "core/simulation/demo_dataset.h"
#include "core/simulation/simulator.h"
#include "widgets/document/document.h"
#include "widgets/panels/evaluation_panel.h"
#include "widgets/panels/review_actions.h"
#include "widgets/panels/review_queue_model.h"
#include "widgets/panels/review_queue_panel.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFontMetrics>
#include <QHeaderView>
#include <QLabel>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QStyle>
#include <QTableView>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <iostream>
#include <limits>
#include <thread>
#include <tuple>
#include <utility>

namespace swarmtrack {
namespace {

constexpr FrameIndex kFrames = 60;

// Processes events until `done` holds or `timeout_ms` passes.
bool WaitFor(const std::function<bool()>& done, int timeout_ms = 20000) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeout_ms) return false;
    QTest::qWait(10);
  }
  return true;
}

Track MakeTrack(const StereoRig& rig, TrackId id, FrameIndex first, FrameIndex last,
                const std::function<Eigen::Vector3d(FrameIndex)>& path) {
  Track track{id, "", {}};
  for (FrameIndex f = first; f <= last; ++f) {
    TrackPoint point;
    point.frame = f;
    point.position = path(f);
    point.left = rig.left.Project(point.position);
    point.right = rig.right.Project(point.position);
    track.points.push_back(point);
  }
  return track;
}

// Tracks 1 and 2 span the volume [0.2, 0.8]^3 for the whole sequence. Track 5
// breaks off inside the volume at frame 29 and track 6 picks it up at frame
// 31 (one broken track); tracks 7 and 8 pass 0.005 apart at frame 45 (closer
// than 0.02); track 9 appears from nowhere at frame 20.
TrackSet MakePlantedTracks(const StereoRig& rig) {
  const double s = 0.6 / (kFrames - 1);
  TrackSet tracks;
  tracks.Add(MakeTrack(rig, 1, 0, kFrames - 1,
                       [&](FrameIndex f) { return Eigen::Vector3d(0.2 + s * f, 0.2, 0.2); }));
  tracks.Add(MakeTrack(rig, 2, 0, kFrames - 1,
                       [&](FrameIndex f) { return Eigen::Vector3d(0.8 - s * f, 0.8, 0.8); }));
  const auto broken = [](FrameIndex f) { return Eigen::Vector3d(0.5, 0.4 + 0.002 * f, 0.45); };
  tracks.Add(MakeTrack(rig, 5, 0, 29, broken));
  tracks.Add(MakeTrack(rig, 6, 31, kFrames - 1, broken));
  tracks.Add(MakeTrack(rig, 7, 0, kFrames - 1, [](FrameIndex f) {
    return Eigen::Vector3d(0.3, 0.5 + 0.005 * (f - 45), 0.65);
  }));
  tracks.Add(MakeTrack(rig, 8, 0, kFrames - 1, [](FrameIndex f) {
    return Eigen::Vector3d(0.305, 0.5 - 0.005 * (f - 45), 0.65);
  }));
  tracks.Add(MakeTrack(rig, 9, 20, kFrames - 1,
                       [](FrameIndex f) { return Eigen::Vector3d(0.62, 0.35 + 0.002 * f, 0.4); }));
  return tracks;
}

TrackSet WithVerified(TrackSet tracks, const std::vector<TrackId>& ids) {
  for (TrackId id : ids) {
    for (TrackPoint& point : tracks.Find(id)->points) point.flags |= kFlagVerified;
  }
  return tracks;
}

// One window for every test (a window costs about a second under Xvfb);
// each test loads its own tracks and starts from the default options.
class ReviewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    window_ = new MainWindow;
    window_->resize(1400, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_));
  }
  static void TearDownTestSuite() {
    delete window_;
    window_ = nullptr;
  }

  void SetUp() override {
    rig_ = MakeProtocolRig();
    document()->setRig(rig_, "protocol-rig.yml");
    document()->loadGroundTruth({});
    document()->setCurrentFrame(0);
    queue()->setOptions(ReviewOptions());
    evaluation()->setOptions(EvaluationOptions(), true);
    evaluation()->errorsOnlyBox()->setChecked(false);
    actions()->evaluationDock()->hide();
    actions()->showReview();
  }

  Document* document() const { return window_->document(); }
  ReviewActions* actions() const { return window_->reviewActions(); }
  ReviewQueuePanel* queue() const { return actions()->reviewPanel(); }
  EvaluationPanel* evaluation() const { return actions()->evaluationPanel(); }

  void loadAndBuild(TrackSet tracks) {
    QSignalSpy built(queue(), &ReviewQueuePanel::queueBuilt);
    document()->loadTracks(std::move(tracks));
    ASSERT_TRUE(WaitFor([&] { return !built.isEmpty() && !queue()->isBuilding(); }));
  }

  static MainWindow* window_;
  StereoRig rig_;
};

MainWindow* ReviewTest::window_ = nullptr;

using ItemKey = std::tuple<ReviewKind, FrameIndex, std::vector<TrackId>>;

std::vector<ItemKey> Keys(const std::vector<ReviewItem>& items) {
  std::vector<ItemKey> keys;
  for (const ReviewItem& item : items) keys.emplace_back(item.kind, item.frame, item.track_ids);
  std::sort(keys.begin(), keys.end());
  return keys;
}

TEST_F(ReviewTest, QueueListsTheBreakAndTheCloseApproach) {
  actions()->showReview();
  loadAndBuild(MakePlantedTracks(rig_));
  std::vector<ItemKey> expected = {
      {ReviewKind::kBrokenTrack, 29, {5, 6}},
      {ReviewKind::kCloseApproach, 45, {7, 8}},
      {ReviewKind::kTrackStart, 20, {9}},
  };
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(Keys(queue()->model()->items()), expected);
  // The table shows them with their words.
  QTableView* table = queue()->tableView();
  ASSERT_EQ(table->model()->rowCount(), 3);
  bool close_listed = false;
  for (int row = 0; row < 3; ++row) {
    const QString kind = table->model()->index(row, ReviewQueueModel::kKind).data().toString();
    const QString ids = table->model()->index(row, ReviewQueueModel::kTracks).data().toString();
    const QString reason = table->model()->index(row, ReviewQueueModel::kReason).data().toString();
    EXPECT_FALSE(reason.isEmpty());
    if (kind == ReviewKindText(ReviewKind::kCloseApproach)) {
      close_listed = true;
      EXPECT_EQ(ids, "7, 8");
      EXPECT_EQ(table->model()->index(row, ReviewQueueModel::kFrame).data().toInt(), 45);
    }
  }
  EXPECT_TRUE(close_listed);
  EXPECT_EQ(queue()->remainingCount(), 3);
  EXPECT_EQ(queue()->verifiedTrackCount(), 0);
  EXPECT_TRUE(queue()->progressLabel()->text().contains("0 of 7"));
}

TEST_F(ReviewTest, NextAndPreviousJumpSelectAndSkipReviewedItems) {
  loadAndBuild(MakePlantedTracks(rig_));
  const std::vector<ReviewItem> items = queue()->model()->items();
  ASSERT_EQ(items.size(), 3u);
  QSignalSpy focus(document(), &Document::focusRequested);

  // N from the main window: the first (highest ranked) item.
  window_->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_));
  QTest::keyClick(window_, Qt::Key_N);
  EXPECT_EQ(document()->currentFrame(), items[0].frame);
  EXPECT_EQ(document()->selection(),
            QSet<TrackId>(items[0].track_ids.begin(), items[0].track_ids.end()));
  ASSERT_EQ(focus.count(), 1);
  EXPECT_EQ(focus.takeFirst().at(0).value<QSet<TrackId>>(), document()->selection());

  QTest::keyClick(window_, Qt::Key_N);
  EXPECT_EQ(document()->currentFrame(), items[1].frame);
  // Shift+N goes back.
  QTest::keyClick(window_, Qt::Key_N, Qt::ShiftModifier);
  EXPECT_EQ(document()->currentFrame(), items[0].frame);
  // From the first, Previous wraps to the last.
  actions()->previousAction()->trigger();
  EXPECT_EQ(document()->currentFrame(), items[2].frame);

  // Verifying tracks 7 and 8 reviews the close approach: Next skips it.
  ReviewItem close;
  close.kind = ReviewKind::kCloseApproach;
  close.frame = 45;
  close.track_ids = {7, 8};
  const int close_rank = queue()->model()->rankOf(close);
  ASSERT_GE(close_rank, 0);
  loadAndBuild(WithVerified(document()->tracks(), {7, 8}));
  EXPECT_EQ(queue()->verifiedTrackCount(), 2);
  EXPECT_EQ(queue()->remainingCount(), 2);
  EXPECT_TRUE(queue()->model()->isReviewed(queue()->model()->rankOf(items[close_rank])));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(queue()->next());
    EXPECT_NE(document()->currentFrame(), 45);
  }
  // All verified: nothing is left.
  loadAndBuild(WithVerified(document()->tracks(), {5, 6, 9}));
  EXPECT_EQ(queue()->remainingCount(), 0);
  EXPECT_FALSE(queue()->next());
}

TEST_F(ReviewTest, DoubleClickJumpsToTheItem) {
  actions()->showReview();
  loadAndBuild(MakePlantedTracks(rig_));
  QTableView* table = queue()->tableView();
  const QModelIndex index = table->model()->index(2, ReviewQueueModel::kReason);
  const ReviewItem& item = queue()->model()->item(index.data(ReviewQueueModel::kRankRole).toInt());
  const QRect rect = table->visualRect(index);
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, rect.center());
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, rect.center());
  EXPECT_EQ(document()->currentFrame(), item.frame);
  EXPECT_EQ(document()->selection(), QSet<TrackId>(item.track_ids.begin(), item.track_ids.end()));
}

TEST_F(ReviewTest, InvalidThresholdsAreRefusedValidOnesRebuild) {
  loadAndBuild(MakePlantedTracks(rig_));
  ReviewOptions options = queue()->options();
  options.close_distance = 0;
  EXPECT_FALSE(queue()->setOptions(options).empty());
  EXPECT_EQ(queue()->options().close_distance, ReviewOptions().close_distance);
  EXPECT_FALSE(queue()->problemsLabel()->isHidden());
  EXPECT_TRUE(queue()->problemsLabel()->text().contains("close_distance"));

  // 0.004 < 0.005: the close approach is no longer suspicious.
  options.close_distance = 0.004;
  QSignalSpy built(queue(), &ReviewQueuePanel::queueBuilt);
  EXPECT_TRUE(queue()->setOptions(options).empty());
  EXPECT_TRUE(queue()->problemsLabel()->isHidden());
  ASSERT_TRUE(WaitFor([&] { return !built.isEmpty() && !queue()->isBuilding(); }));
  EXPECT_EQ(queue()->model()->items().size(), 2u);
}

// Many long tracks, so that a build takes a good part of a second in Debug.
TrackSet MakeLargeTracks(const StereoRig& rig, int count, FrameIndex frames) {
  TrackSet tracks;
  for (int i = 0; i < count; ++i) {
    const double x = 0.1 + 0.8 * (i % 20) / 19.0, y = 0.1 + 0.8 * (i / 20 % 20) / 19.0;
    tracks.Add(MakeTrack(rig, i, 0, frames - 1, [&](FrameIndex f) {
      return Eigen::Vector3d(x, y, 0.1 + 0.8 * f / (frames - 1));
    }));
  }
  return tracks;
}

TEST_F(ReviewTest, GuiStaysResponsiveAndStaleBuildsAreDropped) {
  QSignalSpy built(queue(), &ReviewQueuePanel::queueBuilt);
  QElapsedTimer clock;
  clock.start();
  qint64 last_tick = 0, longest_gap = 0;
  QTimer ticker;
  ticker.setInterval(20);
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    longest_gap = std::max(longest_gap, now - last_tick);
    last_tick = now;
  });
  const auto tick_for = [&](const std::function<bool()>& done, int timeout_ms) {
    longest_gap = 0;
    ticker.start();
    last_tick = clock.elapsed();
    const bool ok = WaitFor(done, timeout_ms);
    ticker.stop();
    return ok;
  };
  document()->loadTracks(MakeLargeTracks(rig_, 120, 200));
  ASSERT_TRUE(WaitFor([&] { return !built.isEmpty() && !queue()->isBuilding(); }, 60000));
  // The control: the timer's gaps while another thread merely burns CPU as
  // the build does. On a loaded machine the scheduler alone delays the
  // timer, and the test must not blame the queue for that.
  std::atomic<bool> spin{true};
  std::thread burner([&spin] {
    volatile double x = 0;
    while (spin.load()) x = x + 1;
  });
  const qint64 start = clock.elapsed();
  tick_for([&] { return clock.elapsed() - start > 600; }, 2000);
  spin = false;
  burner.join();
  const qint64 idle_gap = longest_gap;

  built.clear();
  const qint64 build_start = clock.elapsed();
  queue()->rebuild();
  ASSERT_TRUE(tick_for([&] { return !built.isEmpty() && !queue()->isBuilding(); }, 60000));
  const qint64 build_ms = clock.elapsed() - build_start;
  EXPECT_GT(build_ms, 200) << "the build was too quick to tell";
  EXPECT_LT(longest_gap, std::max<qint64>(100, idle_gap + 50))
      << "the GUI thread stalled during a " << build_ms
      << " ms build (a busy thread alone: " << idle_gap << " ms)";
  std::cerr << "review queue build " << build_ms << " ms: longest timer gap " << longest_gap
            << " ms (with a busy thread instead: " << idle_gap << " ms)\n";

  // An edit during a build cancels it: only the queue of the new data arrives.
  built.clear();
  queue()->rebuild();
  ASSERT_TRUE(WaitFor([&] { return queue()->isBuilding(); }));
  QTest::qWait(30);
  document()->loadTracks(MakePlantedTracks(rig_));
  ASSERT_TRUE(WaitFor([&] { return !built.isEmpty() && !queue()->isBuilding(); }, 60000));
  QTest::qWait(100);
  EXPECT_EQ(built.count(), 1);
  EXPECT_EQ(queue()->model()->items().size(), 3u);
}

// The demo's swarm (its simulation, without the rendering and detection),
// smaller so that a Debug build reconstructs it in seconds, through the
// reconstruction the GUI runs.
TrackSet ReconstructDemoLikeSwarm(StereoRig* rig) {
  DemoDatasetOptions demo;
  demo.num_objects = 60;
  demo.frames = 100;
  SimulationOptions options = demo.Simulation();
  options.render = false;
  const SimulationResult simulation = Simulate(options);
  *rig = simulation.rig;
  TrackSet tracks;
  EXPECT_EQ(ReconstructDetections(simulation.rig, simulation.left, simulation.right,
                                  ReconstructionRunOptions(), &tracks),
            RunStatus::kSuccess);
  return tracks;
}

TEST_F(ReviewTest, OnTheDemoTheQueueIsGroupedShortAndReadable) {
  StereoRig rig;
  const TrackSet tracks = ReconstructDemoLikeSwarm(&rig);
  ASSERT_GT(tracks.size(), 50u);
  document()->setRig(rig, "demo-rig.yml");
  window_->resize(1280, 800);
  actions()->showReview();
  loadAndBuild(tracks);
  const std::vector<ReviewItem>& items = queue()->model()->items();
  // Short: fewer places than tracks (it used to list several per track).
  EXPECT_LE(items.size(), tracks.size());
  EXPECT_GT(items.size(), 0u);

  FrameIndex first = std::numeric_limits<FrameIndex>::max(), last = 0;
  for (const Track& track : tracks.tracks()) {
    first = std::min(first, track.FirstFrame());
    last = std::max(last, track.LastFrame());
  }
  const ReviewOptions options = queue()->options();
  std::vector<const ReviewItem*> ends, starts;
  for (const ReviewItem& item : items) {
    if (item.kind != ReviewKind::kTrackStart && item.kind != ReviewKind::kTrackEnd) continue;
    // Nothing at the recording's first or last frame, nor at an image border.
    EXPECT_NE(item.frame, item.kind == ReviewKind::kTrackStart ? first : last);
    const Track* track = tracks.Find(item.track_ids.front());
    ASSERT_NE(track, nullptr);
    const TrackPoint& point =
        item.kind == ReviewKind::kTrackStart ? track->points.front() : track->points.back();
    for (const auto& [camera, pixel] :
         {std::pair(&rig.left, point.left), std::pair(&rig.right, point.right)}) {
      const double border =
          std::min({pixel.x(), pixel.y(), camera->width - pixel.x(), camera->height - pixel.y()});
      EXPECT_GT(border, options.border_margin_px - 1) << item.description;
    }
    (item.kind == ReviewKind::kTrackEnd ? ends : starts).push_back(&item);
  }
  // Grouped: no end listed apart from a start that continues it.
  for (const ReviewItem* end : ends) {
    const TrackPoint& e = tracks.Find(end->track_ids.front())->points.back();
    for (const ReviewItem* start : starts) {
      const TrackPoint& s = tracks.Find(start->track_ids.front())->points.front();
      const int gap = s.frame - e.frame;
      if (gap < -options.link_max_overlap || gap > options.link_max_gap) continue;
      EXPECT_GE((s.position - e.position).norm(), options.link_distance)
          << end->description << " / " << start->description;
    }
  }

  // Readable: each reason shows whole in its cell (wrapped as needed), and its tooltip holds it.
  QTableView* table = queue()->tableView();
  QTest::qWait(50);
  const QFontMetrics metrics(table->font());
  const int rows = std::min(table->model()->rowCount(), 8);
  for (int row = 0; row < rows; ++row) {
    const QModelIndex index = table->model()->index(row, ReviewQueueModel::kReason);
    const QString reason = index.data().toString();
    EXPECT_FALSE(reason.contains("margins")) << reason.toStdString();
    EXPECT_EQ(index.data(Qt::ToolTipRole).toString(), reason);
    const QRect cell = table->visualRect(index);
    // As the item view lays out its text: inside a margin on either side.
    const int margin =
        table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table) + 1;
    const QRect needed = metrics.boundingRect(QRect(0, 0, cell.width() - 2 * margin, 10000),
                                              Qt::TextWordWrap, reason);
    EXPECT_LE(needed.height(), cell.height())
        << reason.toStdString() << " in a " << cell.width() << "x" << cell.height() << " cell";
  }
  window_->resize(1400, 900);
}

// Truth 1, 2, 3 over 40 frames, far apart; tracks 11 and 12 follow truths 1
// and 2 until frame 24 and swap from frame 25 on; track 13 is truth 3.
void MakeSwitchedTracks(const StereoRig& rig, TrackSet* truth, TrackSet* tracks) {
  const auto path = [](int g) {
    return [g](FrameIndex f) { return Eigen::Vector3d(0.2 + 0.3 * (g - 1), 0.3 + 0.01 * f, 0.5); };
  };
  for (int g = 1; g <= 3; ++g) truth->Add(MakeTrack(rig, g, 0, 39, path(g)));
  Track a = MakeTrack(rig, 11, 0, 39, path(1));
  Track b = MakeTrack(rig, 12, 0, 39, path(2));
  for (size_t i = 25; i < a.points.size(); ++i) std::swap(a.points[i], b.points[i]);
  tracks->Add(a);
  tracks->Add(b);
  tracks->Add(MakeTrack(rig, 13, 0, 39, path(3)));
}

TEST_F(ReviewTest, EvaluationShowsTheMetricsAndJumpsToTheFirstError) {
  TrackSet truth, tracks;
  MakeSwitchedTracks(rig_, &truth, &tracks);
  document()->loadGroundTruth(truth);
  QSignalSpy evaluated(evaluation(), &EvaluationPanel::evaluated);
  document()->loadTracks(tracks);
  actions()->evaluateAction()->trigger();  // there is a ground truth: no file dialog
  ASSERT_TRUE(actions()->evaluationDock()->isVisible());
  ASSERT_TRUE(WaitFor([&] { return evaluation()->result() && !evaluation()->isEvaluating(); }));

  const EvaluationResult& r = *evaluation()->result();
  EXPECT_EQ(r.space, EvaluationSpace::kWorld);
  EXPECT_EQ(r.truth_tracks, 3);
  EXPECT_EQ(r.complete_tracks, 1);
  EXPECT_EQ(r.false_tracks, 2);
  EXPECT_NEAR(r.ct, 1.0 / 3, 1e-12);
  EXPECT_NEAR(r.cp, 1.0 / 3, 1e-12);
  EXPECT_NEAR(r.pr, 1.0 / 3, 1e-12);
  EXPECT_EQ(r.id_switches, 2);
  EXPECT_EQ(r.misses, 0);
  EXPECT_EQ(r.false_positives, 0);
  EXPECT_NEAR(r.mota, 1 - 2.0 / 120, 1e-12);
  EXPECT_NEAR(r.idf1, 2.0 * (25 + 25 + 40) / 240, 1e-12);
  EXPECT_EQ(evaluation()->metricText("CT"), "33.3 %");
  EXPECT_EQ(evaluation()->metricText("MOTA"), "98.3 %");
  EXPECT_EQ(evaluation()->metricText("IDF1"), "75.0 %");
  EXPECT_EQ(evaluation()->metricText("IDSW"), "2");
  EXPECT_EQ(evaluation()->metricText("FRAG"), "0");

  // Rows: match and first error frame.
  TrackDiagnosisModel* model = evaluation()->model();
  ASSERT_EQ(model->rowCount(), 3);
  const int row_a = model->rowOf(11);
  ASSERT_GE(row_a, 0);
  EXPECT_EQ(model->index(row_a, TrackDiagnosisModel::kTruth).data().toLongLong(), 1);
  EXPECT_EQ(model->index(row_a, TrackDiagnosisModel::kFirstError).data().toInt(), 25);
  EXPECT_EQ(model->index(row_a, TrackDiagnosisModel::kMatched).data().toString(), "25 / 40");
  EXPECT_EQ(model->index(model->rowOf(12), TrackDiagnosisModel::kTruth).data().toLongLong(), 2);
  EXPECT_EQ(model->index(model->rowOf(13), TrackDiagnosisModel::kFirstError).data().toString(), "");

  // Clicking track 12's row jumps to its first error.
  QTableView* table = evaluation()->tableView();
  const QModelIndex index = evaluation()->proxy()->mapFromSource(
      model->index(model->rowOf(12), TrackDiagnosisModel::kFirstError));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(index).center());
  EXPECT_EQ(document()->currentFrame(), 25);
  EXPECT_EQ(document()->selection(), QSet<TrackId>{12});

  // Only tracks with errors: 11 and 12.
  evaluation()->errorsOnlyBox()->setChecked(true);
  EXPECT_EQ(evaluation()->proxy()->rowCount(), 2);
  evaluation()->errorsOnlyBox()->setChecked(false);

  // An edit refreshes the figures: fix the switch by restoring the truth's tracks.
  TrackSet fixed;
  for (const Track& g : truth.tracks()) fixed.Add(Track{g.id + 10, "", g.points});
  evaluated.clear();
  document()->replaceTracks(fixed, "fix");
  ASSERT_TRUE(WaitFor([&] { return !evaluated.isEmpty() && !evaluation()->isEvaluating(); }));
  EXPECT_DOUBLE_EQ(evaluation()->result()->ct, 1.0);
  EXPECT_EQ(evaluation()->result()->id_switches, 0);
  EXPECT_EQ(evaluation()->metricText("IDF1"), "100.0 %");
}

TEST_F(ReviewTest, BadGroundTruthFileIsRefusedAndChangesNothing) {
  TrackSet truth, tracks;
  MakeSwitchedTracks(rig_, &truth, &tracks);
  document()->loadGroundTruth(truth);
  const QString path = QDir::temp().filePath("swarmtrack_review_test_truth.csv");
  {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("track_id,fame,x,y,z\n1,0,0.1,0.2,0.3\n");
  }
  EXPECT_FALSE(evaluation()->loadGroundTruth(path));
  EXPECT_TRUE(document()->groundTruth() == truth);
  EXPECT_TRUE(evaluation()->statusLabel()->text().contains("fame"));
  for (QWidget* widget : QApplication::topLevelWidgets()) {
    if (widget->objectName() == "ErrorDialog") widget->close();
  }
  QFile::remove(path);
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  swarmtrack::VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackTests");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
