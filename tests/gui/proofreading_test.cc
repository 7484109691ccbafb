// Proofreading in the real window under X, driven through QTest: the Tracks
// menu's actions (split, merge, swap, relabel, delete, verify, interpolate),
// dragging a marker to correct a point, the two-click add-point flow with its
// epipolar curve, ground-truth mode, undo and redo. Results are checked on
// the Document's TrackSet against the core edit functions.
#include "app/edit_actions.h"
#include "app/main_window.h"
#include "core/geometry/triangulation.h"
#include "core/tracks/track_edits.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/image_views/image_overlays.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/point_edit_tool.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/panels/track_table_model.h"
#include "widgets/panels/track_table_panel.h"
#include "widgets/scene/track_display.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QFontMetrics>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <QUndoView>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

constexpr int kTracks = 40;
constexpr int kFrames = 60;

class Proofreading : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    fixture_ = MakeHelixFixture(kTracks, kFrames, true);
    LoadFixture(fixture_, window_->document());
    document()->setCurrentFrame(10);
    QTest::qWait(50);
  }

  Document* document() const { return window_->document(); }
  const TrackSet& tracks() const { return document()->tracks(); }
  QUndoStack* stack() const { return document()->undoStack(); }
  ImageView* imageView(View view) const { return window_->stereoViews()->imageView(view); }
  PointEditTool* tool() const { return window_->editActions()->pointTool(); }
  QAction* action(const char* name) const {
    QAction* found = window_->findChild<QAction*>(name);
    EXPECT_NE(found, nullptr) << name;
    return found;
  }

  // Undo everything: the document must be back to the fixture exactly;
  // redo everything: back to `after`.
  void ExpectUndoRedoExact(const TrackSet& after) {
    while (stack()->canUndo()) stack()->undo();
    EXPECT_EQ(tracks(), fixture_.tracks);
    while (stack()->canRedo()) stack()->redo();
    EXPECT_EQ(tracks(), after);
  }

  // Views agree with the data after an edit, without a whole rebuild.
  void ExpectViewsMatchData() {
    EXPECT_EQ(window_->trackTable()->model()->rowCount(), static_cast<int>(tracks().size()));
    int lines = 0;
    for (const Track& track : tracks().tracks()) lines += track.size() >= 2 ? 1 : 0;
    EXPECT_EQ(window_->trackDisplay()->lineCount(), lines);
    int present = 0;
    for (const Track& track : tracks().tracks()) {
      present += track.At(document()->currentFrame()) != nullptr;
    }
    EXPECT_EQ(imageView(View::kLeft)->markerLayer()->count(), present);
  }

  QPoint screenOf(View view, const Eigen::Vector2d& pixel) const {
    return imageView(view)->viewportPointOf(QPointF(pixel.x(), pixel.y()));
  }

  void click(View view, const QPoint& at, Qt::KeyboardModifiers modifiers = {}) {
    QTest::mouseClick(imageView(view)->viewport(), Qt::LeftButton, modifiers, at);
    QTest::qWait(10);
  }

  std::unique_ptr<MainWindow> window_;
  GuiFixture fixture_;
};

TEST_F(Proofreading, MenusCarryTheSharedActionNamesAndShortcuts) {
  EXPECT_EQ(action("SplitTrackAction")->shortcut(), QKeySequence(Qt::Key_S));
  EXPECT_EQ(action("MergeTracksAction")->shortcut(), QKeySequence(Qt::Key_M));
  EXPECT_EQ(action("SwapTracksAction")->shortcut(), QKeySequence(Qt::Key_W));
  EXPECT_EQ(action("RelabelTrackAction")->shortcut(), QKeySequence(Qt::Key_F2));
  EXPECT_EQ(action("DeleteTrackAction")->shortcut(), QKeySequence(Qt::Key_Delete));
  EXPECT_EQ(action("DeletePointsAction")->shortcut(), QKeySequence(Qt::SHIFT | Qt::Key_Delete));
  EXPECT_EQ(action("VerifyTrackAction")->shortcut(), QKeySequence(Qt::Key_V));
  EXPECT_EQ(action("InterpolateGapAction")->shortcut(), QKeySequence(Qt::Key_I));
  EXPECT_EQ(action("AddPointAction")->shortcut(), QKeySequence(Qt::Key_A));
  EXPECT_EQ(action("GroundTruthModeAction")->shortcut(), QKeySequence(Qt::Key_G));
  EXPECT_EQ(action("NewTrackAction")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_T));
  EXPECT_EQ(action("UndoAction")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Z));
  EXPECT_TRUE(action("RedoAction")->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
  EXPECT_TRUE(
      action("RedoAction")->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
  // The Tracks menu sits between View and Tools.
  QStringList titles;
  for (QAction* menu : window_->menuBar()->actions()) titles << menu->text();
  const int tracks_at = titles.indexOf(QObject::tr("T&racks"));
  ASSERT_GE(tracks_at, 1) << titles.join(",").toStdString();
  EXPECT_EQ(titles[tracks_at - 1], QObject::tr("&View"));
  // Nothing selected: the selection-bound edits are off.
  document()->clearSelection();
  EXPECT_FALSE(action("SplitTrackAction")->isEnabled());
  EXPECT_FALSE(action("MergeTracksAction")->isEnabled());
  document()->setSelection({3, 4});
  EXPECT_TRUE(action("MergeTracksAction")->isEnabled());
  EXPECT_TRUE(action("SwapTracksAction")->isEnabled());
  EXPECT_FALSE(action("SplitTrackAction")->isEnabled());
}

TEST_F(Proofreading, SplitAtTheCurrentFrameThenUndoAndRedo) {
  document()->setSelection({3});
  document()->setCurrentFrame(30);
  ASSERT_TRUE(action("SplitTrackAction")->isEnabled());
  action("SplitTrackAction")->trigger();
  const TrackEdit expected = SplitTrack(fixture_.tracks, 3, 30, kTracks);
  TrackSet after = fixture_.tracks;
  ApplyEdit(&after, expected);
  EXPECT_EQ(tracks(), after);
  EXPECT_EQ(tracks().Find(3)->LastFrame(), 29);
  EXPECT_EQ(tracks().Find(kTracks)->FirstFrame(), 30);
  EXPECT_EQ(stack()->count(), 1);
  EXPECT_EQ(stack()->text(0), QString("Split track 3 at frame 30"));
  EXPECT_EQ(document()->selection(), QSet<TrackId>({3, kTracks}));
  ExpectViewsMatchData();
  action("UndoAction")->trigger();
  EXPECT_EQ(tracks(), fixture_.tracks);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({3}));
  ExpectViewsMatchData();
  action("RedoAction")->trigger();
  EXPECT_EQ(tracks(), after);
  // The history view lists the command.
  EXPECT_EQ(window_->editActions()->undoView()->model()->rowCount(), 2);  // <opened> + split
}

TEST_F(Proofreading, MergeThroughItsDialogRejoinsASplitTrack) {
  document()->setSelection({5});
  document()->setCurrentFrame(25);
  action("SplitTrackAction")->trigger();
  ASSERT_NE(tracks().Find(kTracks), nullptr);
  document()->setSelection({5, kTracks});
  QTimer::singleShot(0, [] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    ASSERT_NE(dialog, nullptr);
    EXPECT_EQ(dialog->objectName(), QString("MergeDialog"));
    dialog->findChild<QRadioButton*>("MergeAverage")->setChecked(true);
    dialog->accept();
  });
  action("MergeTracksAction")->trigger();
  // No overlap and no gap: the merge gives back the original track.
  EXPECT_EQ(tracks(), fixture_.tracks);
  EXPECT_EQ(stack()->count(), 2);
  EXPECT_EQ(stack()->text(1), QString("Merge track %1 into track 5").arg(kTracks));
  stack()->undo();
  EXPECT_NE(tracks().Find(kTracks), nullptr);
  EXPECT_EQ(tracks().Find(5)->LastFrame(), 24);
}

TEST_F(Proofreading, MergeAveragesOverlapsAndJoinsGaps) {
  MergeOptions options;
  options.overlap = MergeOverlap::kAverage;
  options.join_gaps = true;
  // Track 6 loses frames 30-39 first, track 9 keeps only frames 35-59.
  ASSERT_TRUE(window_->editActions()->deletePoints(6, 30, 39));
  ASSERT_TRUE(window_->editActions()->deletePoints(9, 0, 34));
  TrackSet before = tracks();
  document()->setSelection({6, 9});
  ASSERT_TRUE(window_->editActions()->mergeSelected(options));
  TrackSet expected = before;
  ApplyEdit(&expected, MergeTracks(before, 6, 9, options, document()->rig()));
  EXPECT_EQ(tracks(), expected);
  EXPECT_EQ(tracks().Find(9), nullptr);
  EXPECT_EQ(stack()->count(), 3);
  ExpectUndoRedoExact(expected);
}

TEST_F(Proofreading, SwapFromTheCurrentFrameFixesAnIdentitySwitch) {
  document()->setSelection({2, 3});
  document()->setCurrentFrame(25);
  action("SwapTracksAction")->trigger();
  const Track& a = *tracks().Find(2);
  const Track& b = *tracks().Find(3);
  EXPECT_EQ(*a.At(24), *fixture_.tracks.Find(2)->At(24));
  EXPECT_EQ(*a.At(25), *fixture_.tracks.Find(3)->At(25));
  EXPECT_EQ(*b.At(40), *fixture_.tracks.Find(2)->At(40));
  EXPECT_EQ(a.label, fixture_.tracks.Find(2)->label);  // labels stay with ids
  EXPECT_EQ(stack()->text(0), QString("Swap tracks 2 and 3 from frame 25"));
  TrackSet after = tracks();
  ExpectUndoRedoExact(after);
}

TEST_F(Proofreading, RelabelRefusesADuplicateIdAndKeepsTheSelection) {
  EXPECT_FALSE(window_->editActions()->relabel(3, 4, std::nullopt));
  EXPECT_EQ(tracks(), fixture_.tracks);
  EXPECT_EQ(stack()->count(), 0);
  if (QWidget* box = window_->findChild<QWidget*>("EditRefusedDialog")) box->close();
  document()->setSelection({3});
  ASSERT_TRUE(window_->editActions()->relabel(3, 100, std::string("queen")));
  EXPECT_EQ(tracks().Find(3), nullptr);
  EXPECT_EQ(tracks().Find(100)->label, "queen");
  EXPECT_EQ(document()->selection(), QSet<TrackId>({100}));
  stack()->undo();
  EXPECT_EQ(tracks(), fixture_.tracks);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({3}));
}

TEST_F(Proofreading, AShortcutWithNothingSelectedSaysWhatItNeeds) {
  document()->clearSelection();
  const auto said = [this](Qt::Key key) {
    window_->statusBar()->clearMessage();
    QTest::keyClick(window_.get(), key);
    return window_->statusBar()->currentMessage();
  };
  EXPECT_TRUE(said(Qt::Key_S).contains("Split needs one selected track"))
      << said(Qt::Key_S).toStdString();
  EXPECT_TRUE(said(Qt::Key_M).contains("two selected tracks"));
  EXPECT_TRUE(said(Qt::Key_W).contains("two selected tracks"));
  EXPECT_TRUE(said(Qt::Key_F2).contains("one selected track"));
  EXPECT_TRUE(said(Qt::Key_Delete).contains("to delete"));
  EXPECT_TRUE(said(Qt::Key_V).contains("to verify"));
  EXPECT_TRUE(said(Qt::Key_I).contains("gap"));
  EXPECT_EQ(stack()->count(), 0);
  // An enabled action's key is left to its shortcut.
  document()->setSelection({3});
  document()->setCurrentFrame(20);
  ASSERT_TRUE(action("SplitTrackAction")->isEnabled());
  EXPECT_FALSE(said(Qt::Key_S).contains("needs"));
}

TEST_F(Proofreading, DeleteVerifyAndInterpolateAreOneStepEach) {
  document()->setSelection({1, 2});
  action("VerifyTrackAction")->trigger();
  for (TrackId id : {1, 2}) {
    for (const TrackPoint& point : tracks().Find(id)->points) {
      EXPECT_TRUE(point.HasFlag(kFlagVerified));
    }
  }
  EXPECT_TRUE(action("VerifyTrackAction")->isChecked());
  // Deleting verified tracks asks first; Cancel keeps them.
  QString asked;
  AnswerNextModal([&asked](QWidget* modal) {
    asked = modal->objectName();
    qobject_cast<QMessageBox*>(modal)->button(QMessageBox::Cancel)->click();
  });
  action("DeleteTrackAction")->trigger();
  EXPECT_EQ(asked, "DeleteVerifiedDialog");
  EXPECT_NE(tracks().Find(1), nullptr);
  EXPECT_EQ(stack()->count(), 1);
  // Delete deletes them, as one undoable step.
  AnswerNextModal([](QWidget* modal) { modal->findChild<QPushButton*>("DeleteButton")->click(); });
  action("DeleteTrackAction")->trigger();
  EXPECT_EQ(tracks().Find(1), nullptr);
  stack()->undo();
  ASSERT_NE(tracks().Find(1), nullptr);
  EXPECT_TRUE(tracks().Find(1)->points.front().HasFlag(kFlagVerified));
  document()->setSelection({1, 2});
  action("VerifyTrackAction")->trigger();  // again: unverified
  EXPECT_FALSE(tracks().Find(1)->points.front().HasFlag(kFlagVerified));
  action("DeleteTrackAction")->trigger();  // not verified: no question
  EXPECT_EQ(tracks().Find(1), nullptr);
  EXPECT_EQ(tracks().Find(2), nullptr);
  EXPECT_EQ(stack()->count(), 3);
  ExpectViewsMatchData();
  stack()->undo();
  EXPECT_NE(tracks().Find(1), nullptr);

  // A gap in track 8 (frames 20-25), filled by Interpolate Gap at frame 22.
  ASSERT_TRUE(window_->editActions()->deletePoints(8, 20, 25));
  document()->setSelection({8});
  document()->setCurrentFrame(22);
  ASSERT_TRUE(action("InterpolateGapAction")->isEnabled());
  action("InterpolateGapAction")->trigger();
  const Track& filled = *tracks().Find(8);
  for (FrameIndex f = 20; f <= 25; ++f) {
    ASSERT_NE(filled.At(f), nullptr) << f;
    EXPECT_TRUE(filled.At(f)->HasFlag(kFlagInterpolated));
    // Linear in 3D on a smooth helix: close to the true point.
    EXPECT_LT((filled.At(f)->position - fixture_.tracks.Find(8)->At(f)->position).norm(), 0.02);
  }
  EXPECT_FALSE(action("InterpolateGapAction")->isEnabled());  // no gap left at frame 22
}

TEST_F(Proofreading, DraggingAMarkerRetriangulatesLiveAndIsOneUndoStep) {
  const TrackId id = 4;
  const TrackPoint original = *tracks().Find(id)->At(10);
  ImageView* view = imageView(View::kLeft);
  const QPoint start = screenOf(View::kLeft, original.left);
  QTest::mousePress(view->viewport(), Qt::LeftButton, {}, start);
  // Move in steps, off the epipolar geometry, to where no detection is near
  // (so nothing snaps).
  // (Any layout: the candidates ring the marker at 40 to 80 screen pixels.)
  QPoint end;
  std::vector<QPoint> offsets;
  for (const int radius : {40, 60, 80}) {
    for (int k = 0; k < 16; ++k) {
      const double angle = k * M_PI / 8;
      offsets.emplace_back(static_cast<int>(std::lround(radius * std::cos(angle))),
                           static_cast<int>(std::lround(radius * std::sin(angle))));
    }
  }
  for (const QPoint& offset : offsets) {
    const QPointF at = view->mapToScene(start + offset);
    double nearest = 1e9;
    for (const Detection& d : document()->detectionsAt(View::kLeft, 10)) {
      nearest = std::min(nearest, std::hypot(d.x - at.x(), d.y - at.y()));
    }
    if (nearest > 2 * tool()->snapRadius(view)) {
      end = start + offset;
      break;
    }
  }
  ASSERT_FALSE(end.isNull()) << "no free spot near the marker";
  for (int step = 1; step <= 8; ++step) {
    QTest::mouseMove(view->viewport(), start + (end - start) * step / 8);
    QTest::qWait(5);
    if (step == 4) {
      // Live: the document already holds the moved point, the label shows.
      EXPECT_NE(tracks().Find(id)->At(10)->left, original.left);
      EXPECT_TRUE(tool()->isDragging());
      EXPECT_TRUE(tool()->dragLabel().contains("px")) << tool()->dragLabel().toStdString();
    }
  }
  QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, end);
  EXPECT_FALSE(tool()->isDragging());
  EXPECT_EQ(stack()->count(), 1) << "the whole drag is one undo step";
  const TrackPoint& moved = *tracks().Find(id)->At(10);
  // The marker keeps its offset from the pointer (the press was not exactly on its centre).
  const QPointF target = view->mapToScene(end) - view->mapToScene(start) +
                         QPointF(original.left.x(), original.left.y());
  EXPECT_NEAR(moved.left.x(), target.x(), 1e-9);
  EXPECT_NEAR(moved.left.y(), target.y(), 1e-9);
  EXPECT_EQ(moved.right, original.right);
  EXPECT_EQ(moved.left_index, -1);
  EXPECT_TRUE(moved.HasFlag(kFlagManual));
  // 2D and 3D agree: the 3D point is the triangulation of the two positions.
  const Triangulation expected = Triangulate(*document()->rig(), moved.left, moved.right);
  EXPECT_LT((moved.position - expected.point).norm(), 1e-9);
  EXPECT_GT(expected.left_error_px, 0.1);  // moved off the epipolar curve
  stack()->undo();
  EXPECT_EQ(tracks(), fixture_.tracks);
  stack()->redo();
  EXPECT_EQ(*tracks().Find(id)->At(10), moved);
}

TEST_F(Proofreading, TheDragLabelStaysInsideTheViewAtItsEdge) {
  // Zoom in with track 4's left marker 24 px from the bottom right corner.
  ImageView* view = imageView(View::kLeft);
  const TrackPoint original = *tracks().Find(4)->At(10);
  const double zoom = 2.0;
  const QSize size = view->viewport()->size();
  view->matchView(zoom, QPointF(original.left.x() - (size.width() / 2.0 - 24) / zoom,
                                original.left.y() - (size.height() / 2.0 - 24) / zoom));
  QTest::qWait(50);
  const QPoint start = screenOf(View::kLeft, original.left);
  ASSERT_GT(start.x(), size.width() - 40) << "the marker is not at the right edge";
  ASSERT_GT(start.y(), size.height() - 40) << "the marker is not at the bottom edge";
  QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::ShiftModifier, start);
  for (int step = 1; step <= 4; ++step) {
    QTest::mouseMove(view->viewport(), start + QPoint(-4 * step, -2 * step));
    QTest::qWait(5);
  }
  ASSERT_TRUE(tool()->isDragging());
  view->viewport()->repaint();
  const QRectF box = tool()->dragLabelBox(View::kLeft);
  EXPECT_FALSE(box.isEmpty()) << "the label is drawn";
  EXPECT_TRUE(QRectF(view->viewport()->rect()).contains(box))
      << box.x() << "," << box.y() << " " << box.width() << "x" << box.height() << " in "
      << size.width() << "x" << size.height();
  QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::ShiftModifier, start + QPoint(-16, -8));
  stack()->undo();
  EXPECT_EQ(tracks(), fixture_.tracks);
}

TEST_F(Proofreading, DragSnapsToANearbyDetectionUnlessShiftIsHeld) {
  // Drag track 4's right marker onto (almost) track 9's right detection.
  const TrackPoint original = *tracks().Find(4)->At(10);
  const TrackPoint& other = *fixture_.tracks.Find(9)->At(10);
  ImageView* view = imageView(View::kRight);
  const QPoint start = screenOf(View::kRight, original.right);
  const QPoint near_other = screenOf(View::kRight, other.right) + QPoint(3, -2);
  QTest::mousePress(view->viewport(), Qt::LeftButton, {}, start);
  QTest::mouseMove(view->viewport(), (start + near_other) / 2);
  QTest::mouseMove(view->viewport(), near_other);
  QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, near_other);
  const TrackPoint& snapped = *tracks().Find(4)->At(10);
  EXPECT_EQ(snapped.right, other.right);
  EXPECT_EQ(snapped.right_index, other.right_index);
  stack()->undo();
  EXPECT_EQ(tracks(), fixture_.tracks);
}

TEST_F(Proofreading, TwoClickAddPointShowsTheEpipolarCurveAndTriangulates) {
  // A point where no track is: its exact projections are the two clicks.
  const Eigen::Vector3d world(0.52, 0.47, 0.33);
  const StereoRig& rig = *document()->rig();
  const Eigen::Vector2d left = rig.left.Project(world);
  const Eigen::Vector2d right = rig.right.Project(world);
  document()->clearSelection();
  action("AddPointAction")->trigger();
  ASSERT_TRUE(tool()->isAdding());
  click(View::kLeft, screenOf(View::kLeft, left), Qt::ShiftModifier);
  ASSERT_EQ(tool()->state(), PointEditTool::State::kAddRight);
  // The right view draws the left point's curve, and it passes through the match.
  const QPolygonF& curve = imageView(View::kRight)->epipolarLayer()->curve();
  ASSERT_GT(curve.size(), 10);
  double nearest = 1e9;
  for (const QPointF& p : curve) {
    nearest = std::min(nearest, std::hypot(p.x() - right.x(), p.y() - right.y()));
  }
  EXPECT_LT(nearest, 2.5);
  const QPointF clicked_left = imageView(View::kLeft)->mapToScene(screenOf(View::kLeft, left));
  const QPointF clicked_right = imageView(View::kRight)->mapToScene(screenOf(View::kRight, right));
  click(View::kRight, screenOf(View::kRight, right), Qt::ShiftModifier);
  EXPECT_FALSE(tool()->isAdding());
  EXPECT_FALSE(imageView(View::kRight)->epipolarLayer()->isPinned());
  const Track* created = tracks().Find(kTracks);
  ASSERT_NE(created, nullptr);
  ASSERT_EQ(created->size(), 1u);
  const TrackPoint& point = created->points[0];
  EXPECT_EQ(point.frame, 10);
  EXPECT_TRUE(point.HasFlag(kFlagManual));
  EXPECT_NEAR(point.left.x(), clicked_left.x(), 1e-9);
  EXPECT_NEAR(point.right.y(), clicked_right.y(), 1e-9);
  // Clicks land within a screen pixel of the projections: the 3D point is close.
  EXPECT_LT((point.position - world).norm(), 0.01);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({kTracks}));
  EXPECT_EQ(stack()->text(0), QString("Create track %1 at frame 10").arg(kTracks));
  stack()->undo();
  EXPECT_EQ(tracks(), fixture_.tracks);
  stack()->redo();
  EXPECT_NE(tracks().Find(kTracks), nullptr);
}

TEST_F(Proofreading, AddPointSnapsTheRightClickToADetectionOnTheCurve) {
  // Track 12 loses its point at frame 10; its detections stay. Clicks a few
  // pixels off both detections snap back onto them.
  ASSERT_TRUE(window_->editActions()->deletePoints(12, 10, 10));
  const TrackPoint& truth = *fixture_.tracks.Find(12)->At(10);
  document()->setSelection({12});
  action("AddPointAction")->trigger();
  QString said;
  QObject::connect(tool(), &PointEditTool::message, [&said](const QString& text) { said = text; });
  click(View::kLeft, screenOf(View::kLeft, truth.left) + QPoint(2, 1));
  click(View::kRight, screenOf(View::kRight, truth.right) + QPoint(-3, 2));
  // It says what it did: a point added to track 12, not a new track.
  EXPECT_TRUE(said.startsWith("Added a point to track 12 at frame 10")) << said.toStdString();
  const TrackPoint* added = tracks().Find(12)->At(10);
  ASSERT_NE(added, nullptr);
  EXPECT_EQ(added->left, truth.left);
  EXPECT_EQ(added->right, truth.right);
  EXPECT_EQ(added->left_index, truth.left_index);
  EXPECT_EQ(added->right_index, truth.right_index);
  EXPECT_LT((added->position - truth.position).norm(), 1e-6);
  EXPECT_EQ(stack()->text(1), QString("Add a point to track 12 at frame 10"));
}

TEST_F(Proofreading, GroundTruthModeAdvancesTheFrameAndExtendsTheNewTrack) {
  action("GroundTruthModeAction")->trigger();
  ASSERT_TRUE(tool()->groundTruthMode());
  action("NewTrackAction")->trigger();
  const StereoRig& rig = *document()->rig();
  for (int i = 0; i < 3; ++i) {
    const FrameIndex frame = document()->currentFrame();
    EXPECT_EQ(frame, 10 + i);
    const Eigen::Vector3d world(0.45 + 0.01 * i, 0.55, 0.3);
    click(View::kLeft, screenOf(View::kLeft, rig.left.Project(world)), Qt::ShiftModifier);
    click(View::kRight, screenOf(View::kRight, rig.right.Project(world)), Qt::ShiftModifier);
  }
  EXPECT_EQ(document()->currentFrame(), 13);
  const Track* created = tracks().Find(kTracks);
  ASSERT_NE(created, nullptr);
  EXPECT_EQ(created->size(), 3u);
  EXPECT_EQ(created->FirstFrame(), 10);
  EXPECT_EQ(created->LastFrame(), 12);
  EXPECT_EQ(stack()->count(), 3);
  EXPECT_TRUE(tool()->isAdding()) << "ground-truth mode keeps adding";
  // Keys: b back a frame, [ and ] to the selected track's ends.
  action("GroundTruthPreviousFrameAction")->trigger();
  EXPECT_EQ(document()->currentFrame(), 12);
  action("TrackStartAction")->trigger();
  EXPECT_EQ(document()->currentFrame(), 10);
  action("TrackEndAction")->trigger();
  EXPECT_EQ(document()->currentFrame(), 12);
  action("NextTrackAction")->trigger();
  EXPECT_EQ(document()->selection(), QSet<TrackId>({0}));  // wraps to the first id
  action("PreviousTrackAction")->trigger();
  EXPECT_EQ(document()->selection(), QSet<TrackId>({kTracks}));
  action("GroundTruthModeAction")->trigger();
  EXPECT_FALSE(tool()->isAdding());
}

TEST_F(Proofreading, KeyboardShortcutsListEveryActionOfTheWindow) {
  const auto rows = window_->editActions()->shortcutRows();
  auto has = [&rows](const QString& text, const QString& keys) {
    for (const auto& row : rows) {
      if (row.text == text && row.shortcuts.contains(keys)) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("Split at Current Frame", "S"));
  EXPECT_TRUE(has("Next Track", "."));
  EXPECT_TRUE(has("Fit to Window", "Ctrl+0"));  // another part of the window
  EXPECT_TRUE(has("Next Frame", "Right"));      // the timeline's action
  action("KeyboardShortcutsAction")->trigger();
  auto* dialog = window_->findChild<QDialog*>("KeyboardShortcutsDialog");
  ASSERT_NE(dialog, nullptr);
  auto* table = dialog->findChild<QTableWidget*>("ShortcutTable");
  ASSERT_NE(table, nullptr);
  EXPECT_GE(table->rowCount(), static_cast<int>(rows.size()));
  ASSERT_TRUE(QTest::qWaitForWindowExposed(dialog));
  QTest::qWait(50);
  // Every column lies inside the table's viewport, and every shortcut fits
  // its cell on one line: nothing is cut off at the right or scrolled away.
  const int viewport_width = table->viewport()->width();
  EXPECT_LE(table->horizontalHeader()->length(), viewport_width);
  EXPECT_LE(table->columnViewportPosition(2) + table->columnWidth(2), viewport_width);
  const QFontMetrics metrics(table->font());
  for (int r = 0; r < table->rowCount(); ++r) {
    const QString keys = table->item(r, 2)->text();
    EXPECT_GE(table->columnWidth(2), metrics.horizontalAdvance(keys)) << keys.toStdString();
    // The command wraps instead of being cut: its row is tall enough.
    const QString command = table->item(r, 1)->text();
    const QRect needed = metrics.boundingRect(QRect(0, 0, table->columnWidth(1) - 8, 10000),
                                              Qt::TextWordWrap, command);
    EXPECT_GE(table->rowHeight(r), needed.height()) << command.toStdString();
  }
  dialog->close();
}

TEST_F(Proofreading, UndoAndRedoOfAnEditGoToTheFrameOfTheEdit) {
  document()->setSelection({2, 3});
  document()->setCurrentFrame(25);
  action("SwapTracksAction")->trigger();
  ASSERT_EQ(stack()->count(), 1);
  document()->setCurrentFrame(50);
  stack()->undo();
  EXPECT_EQ(document()->currentFrame(), 25) << "undoing the swap shows the frame it was made at";
  EXPECT_EQ(tracks(), fixture_.tracks);
  document()->setCurrentFrame(3);
  stack()->redo();
  EXPECT_EQ(document()->currentFrame(), 25) << "redo too";
  // Another kind of edit: a split at frame 40, undone from frame 12.
  document()->setSelection({5});
  document()->setCurrentFrame(40);
  action("SplitTrackAction")->trigger();
  document()->setCurrentFrame(12);
  stack()->undo();
  EXPECT_EQ(document()->currentFrame(), 40);
  stack()->undo();
  EXPECT_EQ(document()->currentFrame(), 25);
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
