// The Document, its undo command and the track table model, without GL.
#include "widgets/document/document.h"

#include "core/base/error.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/track_style.h"
#include "widgets/image_views/point_grid.h"
#include "widgets/panels/statistics_panel.h"
#include "widgets/panels/track_table_model.h"
#include "widgets/tasks/background_task.h"

#include <QApplication>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QElapsedTimer>
#include <QLineSeries>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace swarmtrack {
namespace {

TrackSet TwoTracks() {
  TrackSet set;
  for (TrackId id : {3, 8}) {
    Track track;
    track.id = id;
    for (int f = 0; f < 4; ++f) {
      TrackPoint point;
      point.frame = f + static_cast<int>(id);
      point.position = Eigen::Vector3d(0.1 * f, 0, 0);
      track.points.push_back(point);
    }
    set.Add(track);
  }
  return set;
}

TEST(Document, FrameIsClampedToTheData) {
  Document document;
  QSignalSpy frames(&document, &Document::currentFrameChanged);
  document.setCurrentFrame(5);
  EXPECT_EQ(document.currentFrame(), 0) << "no data: one frame";
  document.loadTracks(TwoTracks());
  EXPECT_EQ(document.frameCount(), 12);  // track 8 ends at frame 11
  document.setCurrentFrame(20);
  EXPECT_EQ(document.currentFrame(), 11);
  document.setCurrentFrame(-3);
  EXPECT_EQ(document.currentFrame(), 0);
  EXPECT_EQ(frames.count(), 2);
  document.loadTracks({});
  EXPECT_EQ(document.frameCount(), 1);
  EXPECT_EQ(document.currentFrame(), 0);
}

TEST(Document, SelectionKeepsOnlyExistingTracksAndSignalsOnChange) {
  Document document;
  document.loadTracks(TwoTracks());
  QSignalSpy spy(&document, &Document::selectionChanged);
  document.setSelection({3, 99});
  EXPECT_EQ(document.selection(), QSet<TrackId>({3}));
  document.setSelection({3});
  EXPECT_EQ(spy.count(), 1) << "an unchanged selection is not announced";
  document.setSelection({});
  EXPECT_EQ(spy.count(), 2);
}

TEST(Document, SelectionChangesFromInsideAHandlerAreIgnored) {
  Document document;
  document.loadTracks(TwoTracks());
  int calls = 0;
  QObject::connect(&document, &Document::selectionChanged, [&] {
    ++calls;
    document.setSelection({8});  // a view echoing back must not recurse
  });
  document.setSelection({3});
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(document.selection(), QSet<TrackId>({3}));
}

TEST(Document, ReplaceTracksIsOneUndoableStep) {
  Document document;
  document.loadTracks(TwoTracks());
  document.setSelection({3, 8});
  TrackSet result;
  Track track;
  track.id = 8;
  TrackPoint point;
  point.frame = 40;
  point.position = Eigen::Vector3d(1, 2, 3);
  track.points.push_back(point);
  result.Add(track);
  QSignalSpy changed(&document, &Document::tracksChanged);
  document.replaceTracks(result, "Reconstruct");
  EXPECT_EQ(document.tracks(), result);
  EXPECT_EQ(document.frameCount(), 41);
  EXPECT_EQ(document.selection(), QSet<TrackId>({8})) << "track 3 is gone";
  EXPECT_EQ(document.undoStack()->count(), 1);
  EXPECT_EQ(document.undoStack()->undoText(), "Reconstruct");
  document.undoStack()->undo();
  EXPECT_EQ(document.tracks(), TwoTracks());
  EXPECT_EQ(document.frameCount(), 12);
  document.undoStack()->redo();
  EXPECT_EQ(document.tracks(), result);
  EXPECT_EQ(changed.count(), 3);
}

TEST(Document, EditTracksIsTheOneWayAnEditBecomesAnUndoStep) {
  Document document;
  document.loadTracks(TwoTracks());
  EXPECT_FALSE(document.editTracks([&] { return DeletePoints(document.tracks(), 3, 3, 3); },
                                   "Delete frame 3", QSet<TrackId>{3}));
  EXPECT_EQ(document.undoStack()->count(), 1);
  EXPECT_EQ(document.undoStack()->undoText(), "Delete frame 3");
  EXPECT_EQ(document.selection(), QSet<TrackId>({3}));
  EXPECT_EQ(document.tracks().Find(3)->points.size(), 3u);

  // A computation that throws is the refusal, in its own words; nothing is pushed.
  const std::optional<QString> refusal = document.editTracks(
      [&] { return DeletePoints(document.tracks(), 99, 0, 0); }, "Delete a track that is not");
  ASSERT_TRUE(refusal.has_value());
  EXPECT_TRUE(refusal->contains("99")) << refusal->toStdString();
  EXPECT_EQ(document.undoStack()->count(), 1);

  // The steps of one drag (one merge key) are one undo step.
  for (FrameIndex frame : {4, 5}) {
    EXPECT_FALSE(document.editTracks(
        [&] { return DeletePoints(document.tracks(), 3, frame, frame); }, "Drag", std::nullopt, 7));
  }
  EXPECT_EQ(document.undoStack()->count(), 2);
  document.undoStack()->undo();
  EXPECT_EQ(document.tracks().Find(3)->points.size(), 3u);
  document.undoStack()->undo();
  EXPECT_EQ(document.tracks(), TwoTracks());
}

TEST(Document, LoadingTracksClearsTheUndoHistory) {
  Document document;
  document.replaceTracks(TwoTracks(), "Run");
  ASSERT_EQ(document.undoStack()->count(), 1);
  document.loadTracks({});
  EXPECT_EQ(document.undoStack()->count(), 0);
}

TEST(Document, HoverOnADetectionEndsWithTheFrame) {
  Document document;
  document.loadTracks(TwoTracks());
  HoverTarget hover;
  hover.kind = HoverTarget::Kind::kDetection;
  hover.detection_index = 2;
  document.setHover(hover);
  document.setCurrentFrame(4);
  EXPECT_EQ(document.hover().kind, HoverTarget::Kind::kNone);
}

TEST(Document, FrameImageComesFromTheSourceAsGray8) {
  Document document;
  LoadFixture(MakeHelixFixture(3, 6, true), &document);
  const QImage image = document.frameImage(View::kRight, 2);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.format(), QImage::Format_Grayscale8);
  EXPECT_EQ(image.size(), QSize(800, 800));
  EXPECT_EQ(qGray(image.pixel(0, 0)), 200);
  const Detection& d = document.detectionsAt(View::kRight, 2)[0];
  EXPECT_EQ(
      qGray(image.pixel(static_cast<int>(std::lround(d.x)), static_cast<int>(std::lround(d.y)))),
      40);
  EXPECT_TRUE(document.frameImage(View::kRight, 6).isNull()) << "past the end";
}

TEST(TrackStyle, ColoursAreStableAndDistinctForNeighbours) {
  EXPECT_EQ(TrackColor(7), TrackColor(7));
  EXPECT_NE(TrackColor(7), TrackColor(8));
  int similar = 0;
  for (TrackId id = 0; id < 100; ++id) {
    if (std::abs(TrackColor(id).hue() - TrackColor(id + 1).hue()) < 10) ++similar;
  }
  EXPECT_LT(similar, 15);
}

TEST(TrackTableModel, SummarisesEveryTrack) {
  Document document;
  LoadFixture(MakeHelixFixture(10, 30, false), &document);
  TrackTableModel model(&document);
  ASSERT_EQ(model.rowCount(), 10);
  EXPECT_EQ(model.columnCount(), TrackTableModel::kColumnCount);
  const int row = model.rowOf(1);
  ASSERT_EQ(row, 1);
  const TrackSummary& s = model.summary(row);
  EXPECT_EQ(s.first_frame, 1);
  EXPECT_EQ(s.last_frame, 28);
  EXPECT_EQ(s.length, 28);
  EXPECT_EQ(s.flags, kFlagManual);
  EXPECT_EQ(model.index(row, TrackTableModel::kFlags).data().toString(), "manual");
  // Speed: the helix step is about radius * 0.15 around, plus the climb.
  const Track& track = *document.tracks().Find(1);
  const double expected =
      (track.points.back().position - track.points.front().position).norm() / 27;
  EXPECT_GE(s.mean_speed, expected);
  EXPECT_LT(s.mean_speed, 0.05);
  EXPECT_EQ(model.index(0, TrackTableModel::kLabel).data().toString(), "fly 0");
  EXPECT_EQ(model.index(4, TrackTableModel::kId).data(TrackTableModel::kTrackIdRole).toLongLong(),
            4);
}

TEST(TrackTableModel, ProxySortsNumericallyAndFilters) {
  Document document;
  LoadFixture(MakeHelixFixture(12, 30, false), &document);
  TrackTableModel model(&document);
  QSortFilterProxyModel proxy;
  proxy.setSourceModel(&model);
  proxy.setSortRole(TrackTableModel::kSortRole);
  proxy.sort(TrackTableModel::kId, Qt::DescendingOrder);
  EXPECT_EQ(proxy.index(0, 0).data(TrackTableModel::kTrackIdRole).toLongLong(), 11);
  EXPECT_EQ(proxy.index(1, 0).data(TrackTableModel::kTrackIdRole).toLongLong(), 10)
      << "10 sorts after 11, not after 1";
  proxy.setFilterKeyColumn(-1);
  proxy.setFilterFixedString("fly");
  EXPECT_EQ(proxy.rowCount(), 4);  // ids 0, 3, 6, 9 have labels
}

TEST(TrackTableModel, FollowsUndo) {
  Document document;
  LoadFixture(MakeHelixFixture(5, 20, false), &document);
  TrackTableModel model(&document);
  document.replaceTracks({}, "Clear");
  EXPECT_EQ(model.rowCount(), 0);
  document.undoStack()->undo();
  EXPECT_EQ(model.rowCount(), 5);
}

// Work that reports each of `steps` units and checks the stop token.
BackgroundTask::Work CountingWork(int steps, std::atomic<int>* done) {
  return [steps, done](const ProgressCallback& progress, const StopToken& stop) {
    for (int i = 0; i < steps; ++i) {
      if (stop.StopRequested()) return RunStatus::kCancelled;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      ++*done;
      progress({"count", i + 1, steps, ""});
    }
    return RunStatus::kSuccess;
  };
}

TEST(BackgroundTask, ForwardsProgressAndFinishesWhileTheEventLoopRuns) {
  BackgroundTask task;
  std::atomic<int> done{0};
  QSignalSpy progress(&task, &BackgroundTask::progress);
  QSignalSpy finished(&task, &BackgroundTask::finished);
  QElapsedTimer clock;
  qint64 last_tick = 0, longest_gap = 0;
  QTimer timer;
  timer.setInterval(10);
  QObject::connect(&timer, &QTimer::timeout, [&] {
    longest_gap = std::max(longest_gap, clock.elapsed() - last_tick);
    last_tick = clock.elapsed();
  });
  clock.start();
  timer.start();
  ASSERT_TRUE(task.start(CountingWork(40, &done)));
  EXPECT_FALSE(task.start(CountingWork(1, &done))) << "one run at a time";
  ASSERT_TRUE(finished.wait(10000));
  EXPECT_EQ(finished.at(0).at(0).value<RunStatus>(), RunStatus::kSuccess);
  EXPECT_EQ(done.load(), 40);
  EXPECT_EQ(progress.count(), 40) << "every report arrives, before finished()";
  EXPECT_EQ(progress.last().at(1).toLongLong(), 40);
  EXPECT_LE(longest_gap, 100) << "the GUI thread kept answering";
  EXPECT_FALSE(task.isRunning());
}

TEST(BackgroundTask, CancelStopsTheWorkSoon) {
  BackgroundTask task;
  std::atomic<int> done{0};
  QSignalSpy finished(&task, &BackgroundTask::finished);
  ASSERT_TRUE(task.start(CountingWork(100000, &done)));
  QTest::qWait(50);
  QElapsedTimer clock;
  clock.start();
  task.cancel();
  ASSERT_TRUE(finished.wait(2000));
  EXPECT_LT(clock.elapsed(), 1000);
  EXPECT_EQ(finished.at(0).at(0).value<RunStatus>(), RunStatus::kCancelled);
  EXPECT_LT(done.load(), 100000);
}

TEST(BackgroundTask, AnExceptionBecomesAFailureWithItsMessage) {
  BackgroundTask task;
  QSignalSpy finished(&task, &BackgroundTask::finished);
  task.start([](const ProgressCallback&, const StopToken&) -> RunStatus {
    throw Error(ErrorCode::kParse, "bad row", {"left.csv", 7, "x"});
  });
  ASSERT_TRUE(finished.wait(2000));
  EXPECT_EQ(finished.at(0).at(0).value<RunStatus>(), RunStatus::kFailed);
  // The message is ErrorText's: the problem, then where (file, line, key).
  const QString message = finished.at(0).at(1).toString();
  EXPECT_TRUE(message.contains("bad row")) << message.toStdString();
  EXPECT_TRUE(message.contains("left.csv")) << message.toStdString();
  EXPECT_TRUE(message.contains("line 7")) << message.toStdString();
}

TEST(StatisticsPanel, ChartsFollowTheData) {
  Document document;
  LoadFixture(MakeHelixFixture(12, 30, false), &document);
  StatisticsPanel panel(&document);
  // Lengths: one bar set whose bars add up to the number of tracks.
  auto* bars = qobject_cast<QBarSeries*>(panel.lengthChart()->series().at(0));
  ASSERT_NE(bars, nullptr);
  double total = 0;
  for (int i = 0; i < bars->barSets().at(0)->count(); ++i) total += bars->barSets().at(0)->at(i);
  EXPECT_EQ(total, 12);
  // Counts: objects per frame equal tracks present; blobs equal detections.
  auto* objects = qobject_cast<QLineSeries*>(panel.countChart()->series().at(0));
  auto* left = qobject_cast<QLineSeries*>(panel.countChart()->series().at(1));
  ASSERT_NE(objects, nullptr);
  ASSERT_EQ(objects->count(), 30);
  for (int f : {0, 6, 29}) {
    int present = 0;
    for (const Track& track : document.tracks().tracks()) present += track.At(f) != nullptr;
    EXPECT_EQ(objects->at(f).y(), present) << "frame " << f;
    EXPECT_EQ(left->at(f).y(), static_cast<double>(document.detectionsAt(View::kLeft, f).size()));
  }
  // Speed: a median per frame with moving tracks, positive.
  auto* median = qobject_cast<QLineSeries*>(panel.speedChart()->series().at(1));
  ASSERT_NE(median, nullptr);
  EXPECT_EQ(median->count(), 29);  // frame 0 has no previous point
  EXPECT_GT(median->at(5).y(), 0);
  document.loadTracks({});
  EXPECT_EQ(qobject_cast<QLineSeries*>(panel.countChart()->series().at(0))->at(6).y(), 0);
}

TEST(StatisticsPanel, ATrackWithoutPointsIsNotCounted) {
  Document document;
  LoadFixture(MakeHelixFixture(3, 10, false), &document);
  TrackSet tracks = document.tracks();
  Track empty;
  empty.id = tracks.NextFreeId();
  tracks.Add(empty);  // e.g. every point deleted in a range
  document.loadTracks(tracks);
  StatisticsPanel panel(&document);
  auto* bars = qobject_cast<QBarSeries*>(panel.lengthChart()->series().at(0));
  ASSERT_NE(bars, nullptr);
  double total = 0;
  for (int i = 0; i < bars->barSets().at(0)->count(); ++i) total += bars->barSets().at(0)->at(i);
  EXPECT_EQ(total, 3);
}

TEST(PointGrid, FindsTheNearestPointWithinTheRadius) {
  PointGrid grid;
  grid.Reset(QRectF(0, 0, 800, 600), 32);
  grid.Insert({100, 100}, 0);
  grid.Insert({105, 100}, 1);
  grid.Insert({500, 500}, 2);
  grid.Insert({-40, 900}, 3);  // outside: clamped into a border cell
  EXPECT_EQ(grid.Nearest({104, 101}, 8), 1);
  EXPECT_EQ(grid.Nearest({99, 99}, 8), 0);
  EXPECT_EQ(grid.Nearest({300, 300}, 8), -1);
  EXPECT_EQ(grid.Nearest({531, 500}, 32), 2) << "the neighbouring cell is searched";
  EXPECT_EQ(grid.Nearest({-38, 899}, 5), 3);
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
