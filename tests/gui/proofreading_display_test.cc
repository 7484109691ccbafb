// What proofreading shows, in the real window under X: verified tracks in
// the track table (a check column beside the id) and in the views (a check
// mark in the images, a ring in 3D); the selected track standing out in 3D
// with whole tracks, the others dimmed unless the user turns that off (and
// remembered); and the evaluation panel in words a biologist uses, with the
// paper's terms in tooltips and MOTP in millimetres.
#include "app/language.h"
#include "app/main_window.h"
#include "core/tracks/track_edits.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/image_views/image_overlays.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/panels/evaluation_panel.h"
#include "widgets/panels/review_actions.h"
#include "widgets/panels/track_table_model.h"
#include "widgets/panels/track_table_panel.h"
#include "widgets/scene/scene_view.h"
#include "widgets/scene/track_display.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

#include <functional>
#include <memory>

namespace swarmtrack {
namespace {

constexpr int kTracks = 40;
constexpr int kFrames = 60;
constexpr const char* kDimKey = "view3d/dimUnselected";

bool WaitFor(const std::function<bool()>& done, int timeout_ms = 20000) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeout_ms) return false;
    QTest::qWait(10);
  }
  return true;
}

// Pixels that differ between two grabs of the same size inside `rect`.
int DifferentPixels(const QImage& a, const QImage& b, const QRect& rect) {
  int count = 0;
  const QRect inside = rect.intersected(a.rect());
  for (int y = inside.top(); y <= inside.bottom(); ++y) {
    for (int x = inside.left(); x <= inside.right(); ++x) {
      if (a.pixel(x, y) != b.pixel(x, y)) ++count;
    }
  }
  return count;
}

// Saturated, bright pixels: the track lines, not the grey background.
int ColoredPixels(const QImage& picture) {
  int colored = 0;
  for (int y = 0; y < picture.height(); y += 2) {
    for (int x = 0; x < picture.width(); x += 2) {
      const QColor c = picture.pixelColor(x, y);
      if (c.saturation() > 120 && c.value() > 120) ++colored;
    }
  }
  return colored;
}

QImage Rendered(VtkViewWidget* view) {
  view->requestRender();
  QTest::qWait(100);
  return view->grabFramebuffer();
}

class ProofreadingDisplay : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().remove(kDimKey);  // the default, whatever an earlier run stored
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    fixture_ = MakeHelixFixture(kTracks, kFrames, true);
    LoadFixture(fixture_, window_->document());
    document()->setCurrentFrame(10);
    QTest::qWait(50);
  }
  void TearDown() override {
    window_.reset();
    QSettings().remove(kDimKey);
  }

  Document* document() const { return window_->document(); }
  TrackDisplay* display() const { return window_->trackDisplay(); }
  ImageView* imageView(View view) const { return window_->stereoViews()->imageView(view); }
  QAction* action(const char* name) const {
    QAction* found = window_->findChild<QAction*>(name);
    EXPECT_NE(found, nullptr) << name;
    return found;
  }
  QString verifiedCell(TrackId id, int role = Qt::DisplayRole) const {
    TrackTableModel* model = window_->trackTable()->model();
    return model->index(model->rowOf(id), TrackTableModel::kVerified).data(role).toString();
  }

  std::unique_ptr<MainWindow> window_;
  GuiFixture fixture_;
};

TEST_F(ProofreadingDisplay, VerifiedTracksShowInTheTableAndInEveryView) {
  // The check column sits beside the id, not off to the right.
  QTableView* table = window_->trackTable()->tableView();
  EXPECT_EQ(table->horizontalHeader()->visualIndex(TrackTableModel::kVerified), 1);
  EXPECT_EQ(verifiedCell(3), "");
  EXPECT_EQ(imageView(View::kLeft)->markerLayer()->verifiedCount(), 0);
  EXPECT_EQ(display()->verifiedMarkerCount(), 0);

  // The marker of track 3 before and after V, in the left image.
  document()->setSelection({3});
  document()->requestFocus({3});
  QTest::qWait(50);
  ImageView* left = imageView(View::kLeft);
  const std::optional<QPointF> marker = left->markerLayer()->markerOf(3);
  ASSERT_TRUE(marker.has_value());
  const QPoint center = left->viewportPointOf(*marker);
  const QImage before = left->viewport()->grab().toImage();
  action("VerifyTrackAction")->trigger();
  QTest::qWait(50);
  const QImage after = left->viewport()->grab().toImage();

  EXPECT_EQ(document()->tracks().Find(3)->VerifiedPoints(), Verification::kAll);
  EXPECT_EQ(verifiedCell(3), QString::fromUtf8("\u2713"));
  EXPECT_TRUE(verifiedCell(3, Qt::ToolTipRole).contains("verified"));
  for (View view : {View::kLeft, View::kRight}) {
    EXPECT_EQ(imageView(view)->markerLayer()->verifiedCount(), 1);
  }
  EXPECT_EQ(display()->verifiedMarkerCount(), 1);
  // The check mark is drawn below and right of the ring.
  EXPECT_GT(DifferentPixels(before, after, QRect(center + QPoint(4, -6), QSize(14, 14))), 10);

  // Track 4 checked on its first six frames only: a partial mark in the
  // table; at frame 10 its point is not verified, so the views show none.
  const FrameIndex first = document()->tracks().Find(4)->FirstFrame();
  ASSERT_FALSE(
      document()
          ->editTracks([&] { return SetVerified(document()->tracks(), 4, true, first, first + 5); },
                       "verify")
          .has_value());
  EXPECT_EQ(document()->tracks().Find(4)->VerifiedPoints(), Verification::kSome);
  EXPECT_EQ(verifiedCell(4), QString::fromUtf8("(\u2713)"));
  EXPECT_TRUE(verifiedCell(4, Qt::ToolTipRole).contains("6 of its"));
  EXPECT_EQ(imageView(View::kLeft)->markerLayer()->verifiedCount(), 1);
  EXPECT_EQ(display()->verifiedMarkerCount(), 1);

  // Verified first when sorted by the column, descending.
  table->sortByColumn(TrackTableModel::kVerified, Qt::DescendingOrder);
  QSortFilterProxyModel* proxy = window_->trackTable()->proxy();
  EXPECT_EQ(proxy->index(0, 0).data(TrackTableModel::kTrackIdRole).toLongLong(), 3);
  EXPECT_EQ(proxy->index(1, 0).data(TrackTableModel::kTrackIdRole).toLongLong(), 4);

  // A track verified in part is a person's work too: Delete asks first.
  document()->setSelection({4});
  QString asked;
  AnswerNextModal([&asked](QWidget* modal) {
    asked = modal->objectName();
    qobject_cast<QMessageBox*>(modal)->button(QMessageBox::Cancel)->click();
  });
  action("DeleteTrackAction")->trigger();
  EXPECT_EQ(asked, "DeleteVerifiedDialog");
  EXPECT_NE(document()->tracks().Find(4), nullptr);
  // Mark Verified shows checked only when every point of every selected track is.
  EXPECT_FALSE(action("VerifyTrackAction")->isChecked());
  document()->setSelection({3});
  EXPECT_TRUE(action("VerifyTrackAction")->isChecked());

  // Undo takes the marks away again.
  document()->undoStack()->undo();
  document()->undoStack()->undo();
  EXPECT_EQ(verifiedCell(3), "");
  EXPECT_EQ(verifiedCell(4), "");
  EXPECT_EQ(display()->verifiedMarkerCount(), 0);
}

TEST_F(ProofreadingDisplay, SelectedTrackStandsOutIn3dWithWholeTracks) {
  ASSERT_EQ(display()->timeWindow(), 0);  // whole tracks
  QAction* dim = action("DimUnselectedAction");
  EXPECT_TRUE(dim->isChecked());  // on by default
  EXPECT_DOUBLE_EQ(display()->unselectedOpacity(), 1.0);
  const QImage unselected = Rendered(window_->sceneView());

  document()->setSelection({5});
  EXPECT_LT(display()->unselectedOpacity(), 0.5);
  const QImage dimmed = Rendered(window_->sceneView());
  EXPECT_EQ(display()->selectedLineCount(), 1);
  // Far fewer bright line pixels: the 39 others are faint, the selection is not.
  EXPECT_LT(ColoredPixels(dimmed), ColoredPixels(unselected) / 2);
  EXPECT_GT(ColoredPixels(dimmed), 0);

  document()->clearSelection();
  EXPECT_DOUBLE_EQ(display()->unselectedOpacity(), 1.0);

  // Turned off, the others stay as bright with a selection; and it stays off.
  dim->setChecked(false);
  document()->setSelection({5});
  EXPECT_DOUBLE_EQ(display()->unselectedOpacity(), 1.0);
  EXPECT_GT(ColoredPixels(Rendered(window_->sceneView())), ColoredPixels(dimmed) * 2);
  EXPECT_FALSE(QSettings().value(kDimKey, true).toBool());
  MainWindow next;
  next.document()->loadTracks(fixture_.tracks);
  next.document()->setSelection({5});
  QAction* next_dim = next.findChild<QAction*>("DimUnselectedAction");
  ASSERT_NE(next_dim, nullptr);
  EXPECT_FALSE(next_dim->isChecked());
  EXPECT_DOUBLE_EQ(next.trackDisplay()->unselectedOpacity(), 1.0);

  // Back on: dimmed at once, also with a time window.
  dim->setChecked(true);
  EXPECT_LT(display()->unselectedOpacity(), 0.5);
  display()->setTimeWindow(5);
  EXPECT_LT(display()->unselectedOpacity(), 0.5);
  EXPECT_TRUE(QSettings().value(kDimKey, false).toBool());
}

// The truth is the fixture; the tracks are it, 0.5 mm off, with one track
// of each kind of error.
TrackSet MakeEvaluatedTracks(const TrackSet& truth) {
  TrackSet tracks;
  for (Track track : truth.tracks()) {
    for (TrackPoint& point : track.points) point.position.x() += 0.0005;
    tracks.Add(std::move(track));
  }
  // 2 and 3 swap objects from frame 30 to 56 (the last frame of 3).
  Track* a = tracks.Find(2);
  Track* b = tracks.Find(3);
  for (TrackPoint& point : a->points) {
    if (point.frame < 30 || point.frame > 56) continue;
    std::swap(point.position, b->At(point.frame)->position);
  }
  // 5 is far from every object at frame 20 only: a stray point.
  tracks.Find(5)->At(20)->position.z() += 5;
  // 7 is nowhere near any object.
  for (TrackPoint& point : tracks.Find(7)->points) point.position.x() += 10;
  // 8 lacks its last ten frames.
  Track* short_track = tracks.Find(8);
  short_track->points.resize(short_track->points.size() - 10);
  return tracks;
}

TEST_F(ProofreadingDisplay, EvaluationSpeaksPlainWordsWithThePapersTermsInTooltips) {
  ReviewActions* actions = window_->reviewActions();
  EvaluationPanel* evaluation = actions->evaluationPanel();
  document()->loadGroundTruth(fixture_.tracks);
  document()->loadTracks(MakeEvaluatedTracks(fixture_.tracks));
  actions->evaluateAction()->trigger();
  ASSERT_TRUE(actions->evaluationDock()->isVisible());
  ASSERT_TRUE(WaitFor([&] { return evaluation->result() && !evaluation->isEvaluating(); }));

  TrackDiagnosisModel* model = evaluation->model();
  const auto text = [&](TrackId id, int column, int role = Qt::DisplayRole) {
    return model->index(model->rowOf(id), column).data(role).toString();
  };
  const auto color = [&](TrackId id) {
    return model->index(model->rowOf(id), TrackDiagnosisModel::kOutcome)
        .data(Qt::ForegroundRole)
        .value<QColor>();
  };
  EXPECT_EQ(text(1, TrackDiagnosisModel::kOutcome), "Follows one object throughout");
  EXPECT_EQ(text(2, TrackDiagnosisModel::kOutcome), "Switches objects at frame 30");
  EXPECT_EQ(text(2, TrackDiagnosisModel::kFirstError), "30");
  EXPECT_EQ(text(7, TrackDiagnosisModel::kOutcome), "Ghost: no object");
  const int length8 = static_cast<int>(fixture_.tracks.Find(8)->size());
  EXPECT_EQ(text(8, TrackDiagnosisModel::kOutcome),
            QString("Incomplete: covers %1 of %2 frames").arg(length8 - 10).arg(length8));
  // A track right on all but one frame does not read like a ghost.
  EXPECT_EQ(text(5, TrackDiagnosisModel::kOutcome),
            "Strays from its object on 1 frame, first at frame 20");
  EXPECT_NE(color(5), color(7));
  EXPECT_NE(color(5), color(2));
  EXPECT_EQ(color(7), color(2));  // a ghost and a switch are both bad
  EXPECT_EQ(text(5, TrackDiagnosisModel::kFirstError), "20");

  // The paper's verdicts and terms are in the tooltips.
  EXPECT_TRUE(
      text(5, TrackDiagnosisModel::kOutcome, Qt::ToolTipRole).contains("Paper's verdict: False"));
  EXPECT_TRUE(text(1, TrackDiagnosisModel::kOutcome, Qt::ToolTipRole)
                  .contains("Paper's verdict: Complete"));
  const QString header =
      model->headerData(TrackDiagnosisModel::kOutcome, Qt::Horizontal, Qt::ToolTipRole).toString();
  EXPECT_TRUE(header.contains("Correct") && header.contains("Complete")) << header.toStdString();
  for (const char* key : {"CT", "CP", "PR", "MOTA", "IDF1", "MOTP"}) {
    QLabel* tile = evaluation->findChild<QLabel*>(QString("Metric%1").arg(key));
    ASSERT_NE(tile, nullptr) << key;
    EXPECT_GT(tile->toolTip().size(), 40) << key;
  }
  EXPECT_TRUE(evaluation->findChild<QLabel*>("MetricCP")->toolTip().contains("complete"));

  // MOTP in millimetres: every match is 0.5 mm off.
  EXPECT_EQ(evaluation->metricText("MOTP"), "0.50 mm");
  EXPECT_EQ(text(1, TrackDiagnosisModel::kMeanDistance), "0.50");
  EXPECT_EQ(model->headerData(TrackDiagnosisModel::kMeanDistance, Qt::Horizontal).toString(),
            "Mean dist. (mm)");

  // Every column is in view in a dock 640 px wide; the long words are elided.
  window_->resizeDocks({actions->evaluationDock()}, {640}, Qt::Horizontal);
  QTest::qWait(50);
  QTableView* view = evaluation->tableView();
  const QHeaderView* columns = view->horizontalHeader();
  EXPECT_LE(columns->length(), view->viewport()->width() + 1);
  EXPECT_EQ(columns->sectionResizeMode(TrackDiagnosisModel::kOutcome), QHeaderView::Stretch);

  // A click on the switching track goes to its switch.
  QTableView* table = evaluation->tableView();
  const QModelIndex index = evaluation->proxy()->mapFromSource(
      model->index(model->rowOf(2), TrackDiagnosisModel::kOutcome));
  table->scrollTo(index);
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(index).center());
  EXPECT_EQ(document()->currentFrame(), 30);
  EXPECT_EQ(document()->selection(), QSet<TrackId>{2});
}

TEST(DisplayDistance, MetresBecomeMillimetresOtherUnitsStay) {
  EXPECT_EQ(FormatDistance(0.000424, DisplayUnitOf("m")), "0.42 mm");
  EXPECT_EQ(FormatDistance(0.0153, DisplayUnitOf("m")), "15.3 mm");
  EXPECT_EQ(FormatDistance(1.25, DisplayUnitOf("px")), "1.25 px");
  EXPECT_EQ(FormatDistance(250, DisplayUnitOf("mm")), "250 mm");
  EXPECT_EQ(FormatDistance(0.5, DisplayUnitOf("")), "0.50");
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  swarmtrack::VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackTests");
  swarmtrack::InstallTranslators("en");  // English plural forms, as the app shows them
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
