// The workspace under X with real widgets driven by QTest: selection sync
// between the table, the image views and the 3D view, frame stepping, the
// epipolar curve on hover, and loaders that reject bad files.
#include "app/main_window.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/document/track_style.h"
#include "widgets/image_views/image_overlays.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/panels/timeline_panel.h"
#include "widgets/panels/track_table_model.h"
#include "widgets/panels/track_table_panel.h"
#include "widgets/scene/scene_view.h"
#include "widgets/scene/track_display.h"
#include "widgets/scene/vtk_view_widget.h"

#include <Eigen/Core>
#include <QApplication>
#include <QDir>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <fstream>

namespace swarmtrack {
namespace {

constexpr int kTracks = 40;
constexpr int kFrames = 60;

class Workspace : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    fixture_ = MakeHelixFixture(kTracks, kFrames, true);
    LoadFixture(fixture_, window_->document());
    window_->document()->setCurrentFrame(10);
    QTest::qWait(50);
  }

  Document* document() const { return window_->document(); }
  ImageView* imageView(View view) const { return window_->stereoViews()->imageView(view); }
  QTableView* table() const { return window_->trackTable()->tableView(); }

  // Counts pixels close to a colour in a square around a viewport point.
  static int CountColor(const QImage& image, const QPoint& center, int half, const QColor& color) {
    int count = 0;
    for (int y = center.y() - half; y <= center.y() + half; ++y) {
      for (int x = center.x() - half; x <= center.x() + half; ++x) {
        if (!image.rect().contains(x, y)) continue;
        const QColor c = image.pixelColor(x, y);
        if (std::abs(c.red() - color.red()) < 25 && std::abs(c.green() - color.green()) < 25 &&
            std::abs(c.blue() - color.blue()) < 25) {
          ++count;
        }
      }
    }
    return count;
  }

  QPoint markerOnScreen(View view, TrackId id) const {
    const std::optional<QPointF> pixel = imageView(view)->markerLayer()->markerOf(id);
    EXPECT_TRUE(pixel.has_value()) << "track " << id << " has no marker";
    return pixel ? imageView(view)->viewportPointOf(*pixel) : QPoint();
  }

  // Display coordinates (VTK pixels, y up) of a world point in the 3D view.
  QPoint worldToWidget(const Eigen::Vector3d& world) const {
    SceneView* scene = window_->sceneView();
    vtkNew<vtkCoordinate> coordinate;
    coordinate->SetCoordinateSystemToWorld();
    coordinate->SetValue(world.x(), world.y(), world.z());
    const int* display = coordinate->GetComputedDisplayValue(scene->renderer());
    const double dpr = scene->devicePixelRatioF();
    return QPoint(static_cast<int>(display[0] / dpr),
                  static_cast<int>(scene->height() - (display[1] + 1) / dpr));
  }

  std::unique_ptr<MainWindow> window_;
  GuiFixture fixture_;
};

TEST_F(Workspace, ShowsFramesTracksAndPolylines) {
  EXPECT_EQ(window_->trackTable()->model()->rowCount(), kTracks);
  EXPECT_EQ(window_->trackDisplay()->lineCount(), kTracks);
  EXPECT_EQ(window_->trackDisplay()->sphereCount(), imageView(View::kLeft)->markerLayer()->count());
  for (View view : {View::kLeft, View::kRight}) {
    EXPECT_EQ(imageView(view)->detectionLayer()->count(),
              static_cast<int>(fixture_.left.frames[10].size()));
    // The frame is drawn: the bright background and dark discs both show.
    const QImage grab = imageView(view)->viewport()->grab().toImage();
    const Detection& d = document()->detectionsAt(view, 10)[0];
    const QPoint disc = imageView(view)->viewportPointOf(QPointF(d.x, d.y));
    EXPECT_GT(CountColor(grab, disc + QPoint(30, 30), 3, QColor(200, 200, 200)), 40)
        << "background near a disc";
  }
  SceneView* scene = window_->sceneView();
  scene->requestRender();
  QTest::qWait(100);
  const QImage picture = scene->grabFramebuffer();
  int colored = 0;
  for (int y = 0; y < picture.height(); y += 2) {
    for (int x = 0; x < picture.width(); x += 2) {
      const QColor c = picture.pixelColor(x, y);
      if (c.saturation() > 120 && c.value() > 120) ++colored;
    }
  }
  EXPECT_GT(colored, 200) << "coloured polylines are drawn";
}

TEST_F(Workspace, TableSelectionSelectsIn3DAndBothImageViews) {
  const int row = window_->trackTable()
                      ->proxy()
                      ->mapFromSource(window_->trackTable()->model()->index(
                          window_->trackTable()->model()->rowOf(7), 1))
                      .row();
  const QRect cell = table()->visualRect(table()->model()->index(row, 1));
  QTest::mouseClick(table()->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  EXPECT_EQ(document()->selection(), QSet<TrackId>({7}));
  EXPECT_EQ(window_->trackDisplay()->selectedLineCount(), 1);
  for (View view : {View::kLeft, View::kRight}) {
    const QPoint marker = markerOnScreen(view, 7);
    const QImage grab = imageView(view)->viewport()->grab().toImage();
    EXPECT_GT(CountColor(grab, marker, 10, SelectionColor()), 10)
        << "selection ring in view " << static_cast<int>(view);
    // An unselected marker far from the selected one has no ring.
    QPoint other;
    for (TrackId id = 0; id < kTracks; ++id) {
      const std::optional<QPointF> pixel = imageView(view)->markerLayer()->markerOf(id);
      if (!pixel) continue;
      other = imageView(view)->viewportPointOf(*pixel);
      if ((other - marker).manhattanLength() > 60) break;
    }
    ASSERT_GT((other - marker).manhattanLength(), 60);
    EXPECT_EQ(CountColor(grab, other, 6, SelectionColor()), 0) << "unselected marker";
  }
}

TEST_F(Workspace, MarkerClickSelectsInTheTable) {
  const QPoint marker = markerOnScreen(View::kRight, 21);
  QTest::mouseClick(imageView(View::kRight)->viewport(), Qt::LeftButton, Qt::NoModifier, marker);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({21}));
  const QModelIndexList rows = table()->selectionModel()->selectedRows();
  ASSERT_EQ(rows.size(), 1);
  EXPECT_EQ(rows[0].data(TrackTableModel::kTrackIdRole).toLongLong(), 21);
  // Ctrl-click adds; a click on empty image clears.
  QTest::mouseClick(imageView(View::kRight)->viewport(), Qt::LeftButton, Qt::ControlModifier,
                    markerOnScreen(View::kRight, 5));
  EXPECT_EQ(table()->selectionModel()->selectedRows().size(), 2);
  QTest::mouseClick(imageView(View::kRight)->viewport(), Qt::LeftButton, Qt::NoModifier,
                    QPoint(2, 2));
  EXPECT_TRUE(document()->selection().isEmpty());
  EXPECT_TRUE(table()->selectionModel()->selectedRows().isEmpty());
}

TEST_F(Workspace, ClickOnASphereIn3DSelectsItsTrack) {
  SceneView* scene = window_->sceneView();
  scene->requestRender();
  QTest::qWait(100);
  // Click the sphere that lies farthest from any other on screen.
  TrackId best = -1;
  QPoint best_point;
  int best_gap = 0;
  for (const Track& track : document()->tracks().tracks()) {
    const TrackPoint* point = track.At(10);
    if (!point) continue;
    const QPoint p = worldToWidget(point->position);
    int gap = 1 << 30;
    for (const Track& other : document()->tracks().tracks()) {
      const TrackPoint* q = other.At(10);
      if (!q || other.id == track.id) continue;
      gap = std::min(gap, (worldToWidget(q->position) - p).manhattanLength());
    }
    if (gap > best_gap) {
      best_gap = gap;
      best = track.id;
      best_point = p;
    }
  }
  ASSERT_GT(best_gap, 12);
  QTest::mouseClick(scene, Qt::LeftButton, Qt::NoModifier, best_point);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({best}));
  const QModelIndexList rows = table()->selectionModel()->selectedRows();
  ASSERT_EQ(rows.size(), 1);
  EXPECT_EQ(rows[0].data(TrackTableModel::kTrackIdRole).toLongLong(), best);
}

// Drags the 3D view by `pixels` to the right in steps, as a user does, and
// returns the angle the camera turned by, in degrees.
double DragAndMeasureTurn(SceneView* scene, int pixels) {
  vtkCamera* camera = scene->renderer()->GetActiveCamera();
  Eigen::Vector3d before;
  camera->GetDirectionOfProjection(before.data());
  const QPoint start(scene->width() / 3, scene->height() / 2);
  QTest::mousePress(scene, Qt::LeftButton, Qt::NoModifier, start);
  constexpr int kSteps = 8;
  for (int step = 1; step <= kSteps; ++step) {
    QMouseEvent move(QEvent::MouseMove, QPointF(start + QPoint(pixels * step / kSteps, 0)),
                     scene->mapToGlobal(QPointF(start + QPoint(pixels * step / kSteps, 0))),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(scene, &move);
    scene->grabFramebuffer();  // draws the moving frame, which adapts the resolution
  }
  Eigen::Vector3d after;
  camera->GetDirectionOfProjection(after.data());
  EXPECT_TRUE(scene->isInteracting());
  QTest::mouseRelease(scene, Qt::LeftButton, Qt::NoModifier, start + QPoint(pixels, 0));
  return std::acos(std::clamp(before.normalized().dot(after.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

TEST_F(Workspace, MovingPictureIsDrawnCoarserTurnsTheSameAndTheStillIsFull) {
  SceneView* scene = window_->sceneView();
  const double dpr = scene->devicePixelRatioF();
  const auto full_size = [&] {
    return std::make_pair(static_cast<int>(std::lround(scene->width() * dpr)),
                          static_cast<int>(std::lround(scene->height() * dpr)));
  };
  const auto render_size = [&] {
    const int* size = scene->renderWindow()->GetSize();
    return std::make_pair(size[0], size[1]);
  };
  EXPECT_EQ(render_size(), full_size());

  // Full resolution while moving.
  scene->setInteractiveFrameSeconds(0);
  const double full_turn = DragAndMeasureTurn(scene, 120);
  EXPECT_GT(full_turn, 5.0);

  // A frame time no machine reaches: the moving picture drops to the coarsest
  // resolution, yet the same pointer motion turns the camera as much.
  scene->setInteractiveFrameSeconds(1e-6);
  const double coarse_turn = DragAndMeasureTurn(scene, 120);
  EXPECT_DOUBLE_EQ(scene->interactionRenderScale(), VtkViewWidget::kMinimumInteractionRenderScale);
  EXPECT_NEAR(coarse_turn, full_turn, 0.1 * full_turn);
  EXPECT_GT(scene->lastInteractiveFrameSeconds(), 0.0);

  // Released: the still picture and picking are at full resolution again.
  EXPECT_FALSE(scene->isInteracting());
  EXPECT_EQ(render_size(), full_size());
  const QImage still = scene->grabFramebuffer();
  EXPECT_EQ(still.width(), full_size().first);

  // A wheel step starts an interaction; losing the focus to a popup ends it
  // (no release will come), back to the full picture.
  QWheelEvent wheel(QPointF(scene->width() / 2.0, scene->height() / 2.0),
                    scene->mapToGlobal(QPointF(scene->width() / 2.0, scene->height() / 2.0)),
                    QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                    false);
  QApplication::sendEvent(scene, &wheel);
  EXPECT_TRUE(scene->isInteracting());
  QFocusEvent focus_out(QEvent::FocusOut, Qt::PopupFocusReason);
  QApplication::sendEvent(scene, &focus_out);
  EXPECT_FALSE(scene->isInteracting());
  EXPECT_EQ(render_size(), full_size());
}

TEST_F(Workspace, FrameSteppingUpdatesAllViews) {
  const QPointF left_before = *imageView(View::kLeft)->markerLayer()->markerOf(3);
  window_->activateWindow();
  QTest::qWait(20);
  QTest::keyClick(window_.get(), Qt::Key_Right);
  EXPECT_EQ(document()->currentFrame(), 11);
  EXPECT_EQ(window_->timeline()->slider()->value(), 11);
  EXPECT_EQ(window_->timeline()->frameSpinBox()->value(), 11);
  const Eigen::Vector2d expected = document()->tracks().Find(3)->At(11)->left;
  const QPointF left_after = *imageView(View::kLeft)->markerLayer()->markerOf(3);
  EXPECT_NE(left_before, left_after);
  EXPECT_NEAR(left_after.x(), expected.x(), 1e-9);
  EXPECT_NEAR(left_after.y(), expected.y(), 1e-9);
  EXPECT_EQ(imageView(View::kRight)->detectionLayer()->count(),
            static_cast<int>(fixture_.right.frames[11].size()));
  QTest::keyClick(window_.get(), Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_EQ(document()->currentFrame(), 21);
  QTest::keyClick(window_.get(), Qt::Key_Left);
  EXPECT_EQ(document()->currentFrame(), 20);
  QTest::keyClick(window_.get(), Qt::Key_End);
  EXPECT_EQ(document()->currentFrame(), kFrames - 1);
  // Only tracks present in the last frame have spheres.
  int present = 0;
  for (const Track& track : document()->tracks().tracks())
    present += track.At(kFrames - 1) != nullptr;
  EXPECT_EQ(window_->trackDisplay()->sphereCount(), present);
  QTest::keyClick(window_.get(), Qt::Key_Home);
  EXPECT_EQ(document()->currentFrame(), 0);
  window_->timeline()->frameSpinBox()->setValue(33);
  EXPECT_EQ(document()->currentFrame(), 33);
}

// How many of the first `lanes` lanes lie wholly inside the timeline's scroll area.
int VisibleLanes(TimelinePanel* timeline, int lanes) {
  QWidget* viewport = timeline->lanesScrollArea()->viewport();
  const QPoint offset = timeline->lanes()->mapTo(viewport, QPoint(0, 0));
  int visible = 0;
  for (int lane = 0; lane < lanes; ++lane) {
    visible += viewport->rect().contains(timeline->lanes()->laneRect(lane).translated(offset));
  }
  return visible;
}

TEST_F(Workspace, TheTimelineShowsALanePerSelectedTrackAndScrollsBeyondFour) {
  TimelinePanel* timeline = window_->timeline();
  document()->setSelection({2, 5, 9});
  QTest::qWait(100);
  ASSERT_EQ(timeline->lanes()->laneCount(), 3);
  EXPECT_EQ(VisibleLanes(timeline, 3), 3) << "the dock grows to show every selected track";
  // Ten tracks: the first four in view, all of them drawn, a scroll bar for the rest.
  document()->setSelection({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  QTest::qWait(100);
  ASSERT_EQ(timeline->lanes()->laneCount(), 10);
  EXPECT_GE(VisibleLanes(timeline, 10), TimelinePanel::kVisibleLanes);
  EXPECT_GE(timeline->lanes()->height(), TrackLanesWidget::heightForLanes(10));
  EXPECT_TRUE(timeline->lanesScrollArea()->verticalScrollBar()->isVisible());
  timeline->lanesScrollArea()->verticalScrollBar()->setValue(
      timeline->lanesScrollArea()->verticalScrollBar()->maximum());
  QTest::qWait(20);
  const QPoint offset =
      timeline->lanes()->mapTo(timeline->lanesScrollArea()->viewport(), QPoint(0, 0));
  EXPECT_TRUE(timeline->lanesScrollArea()->viewport()->rect().contains(
      timeline->lanes()->laneRect(9).translated(offset)))
      << "the last lane can be scrolled into view";
}

TEST_F(Workspace, PlaybackAdvancesFrames) {
  window_->timeline()->setPlaying(true);
  QTest::qWait(400);
  window_->timeline()->setPlaying(false);
  EXPECT_GT(document()->currentFrame(), 11);
}

TEST_F(Workspace, EpipolarCurveOfAHoveredMarkerPassesThroughItsCorrespondence) {
  for (TrackId id : {4, 17, 30}) {
    const QPoint marker = markerOnScreen(View::kLeft, id);
    QTest::mouseMove(imageView(View::kLeft)->viewport(), marker);
    QTest::qWait(20);
    ASSERT_EQ(document()->hover().kind, HoverTarget::Kind::kTrack);
    EXPECT_EQ(document()->hover().track, id);
    const QPolygonF& curve = imageView(View::kRight)->epipolarLayer()->curve();
    ASSERT_GE(curve.size(), 10) << "a curve is drawn in the right view";
    EXPECT_TRUE(imageView(View::kLeft)->epipolarLayer()->curve().isEmpty());
    // The true correspondence: the right projection of the same 3D point.
    const Eigen::Vector2d truth =
        fixture_.rig.right.Project(document()->tracks().Find(id)->At(10)->position);
    double nearest = 1e9;
    for (int i = 1; i < curve.size(); ++i) {
      const Eigen::Vector2d a(curve[i - 1].x(), curve[i - 1].y());
      const Eigen::Vector2d b(curve[i].x(), curve[i].y());
      const double t = std::clamp((truth - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (a + t * (b - a) - truth).norm());
    }
    EXPECT_LT(nearest, 1.0) << "track " << id;
  }
  QTest::mouseMove(imageView(View::kLeft)->viewport(), QPoint(3, 3));
  QTest::qWait(20);
  EXPECT_TRUE(imageView(View::kRight)->epipolarLayer()->curve().isEmpty());
}

TEST_F(Workspace, HoveringADetectionDrawsItsCurveInTheOtherView) {
  const Detection& d = document()->detectionsAt(View::kRight, 10)[2];
  QTest::mouseMove(imageView(View::kRight)->viewport(),
                   imageView(View::kRight)->viewportPointOf(QPointF(d.x, d.y) + QPointF(0, 30)));
  document()->setHover({});
  // Markers cover detections of tracked objects; hide them to reach one.
  window_->stereoViews()->setLayerVisible(ImageView::Layer::kMarkers, false);
  QTest::mouseMove(imageView(View::kRight)->viewport(),
                   imageView(View::kRight)->viewportPointOf(QPointF(d.x, d.y)));
  QTest::qWait(20);
  EXPECT_EQ(document()->hover().kind, HoverTarget::Kind::kDetection);
  EXPECT_EQ(document()->hover().detection_index, 2);
  EXPECT_GE(imageView(View::kLeft)->epipolarLayer()->curve().size(), 10);
}

TEST_F(Workspace, DoubleClickInTheTableJumpsToTheFirstFrameAndFramesTheTrack) {
  TrackTablePanel* panel = window_->trackTable();
  const QModelIndex index =
      panel->proxy()->mapFromSource(panel->model()->index(panel->model()->rowOf(6), 0));
  const QRect cell = table()->visualRect(index);
  QSignalSpy spy(table(), &QAbstractItemView::doubleClicked);
  // Qt 6's mouseDClick needs the press of a first click before it.
  QTest::mouseClick(table()->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  QTest::mouseDClick(table()->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  EXPECT_EQ(spy.count(), 1);
  const Track& track = *document()->tracks().Find(6);
  EXPECT_EQ(document()->currentFrame(), track.FirstFrame());
  EXPECT_EQ(document()->selection(), QSet<TrackId>({6}));
  for (View view : {View::kLeft, View::kRight}) {
    EXPECT_GE(imageView(view)->zoom(), 2.0);
    const QPoint marker = markerOnScreen(view, 6);
    const QPoint center = imageView(view)->viewport()->rect().center();
    EXPECT_LT((marker - center).manhattanLength(), 4) << "marker in the centre";
  }
}

TEST_F(Workspace, TableFilterKeepsMatchingRows) {
  window_->trackTable()->filterEdit()->setText("fly");
  EXPECT_EQ(table()->model()->rowCount(), (kTracks + 2) / 3);
}

TEST_F(Workspace, TheSelectionSurvivesTheFilterSoTracksCanBeGatheredByTyping) {
  TrackTablePanel* panel = window_->trackTable();
  const auto click_row = [&](TrackId id, Qt::KeyboardModifiers modifiers) {
    const QModelIndex index =
        panel->proxy()->mapFromSource(panel->model()->index(panel->model()->rowOf(id), 0));
    ASSERT_TRUE(index.isValid()) << id;
    QTest::mouseClick(table()->viewport(), Qt::LeftButton, modifiers,
                      table()->visualRect(index).center());
  };
  // Find track 7 by its id, select it; then find track 25 and add it.
  panel->filterEdit()->setText("7");
  click_row(7, Qt::NoModifier);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({7}));
  panel->filterEdit()->setText("25");
  ASSERT_FALSE(
      panel->proxy()->mapFromSource(panel->model()->index(panel->model()->rowOf(7), 0)).isValid());
  EXPECT_EQ(document()->selection(), QSet<TrackId>({7})) << "hidden by the filter, still selected";
  click_row(25, Qt::ControlModifier);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({7, 25}));
  // Merge and Swap see both.
  EXPECT_TRUE(window_->findChild<QAction*>("MergeTracksAction")->isEnabled());
  // Without the filter both rows show selected.
  panel->filterEdit()->clear();
  EXPECT_EQ(table()->selectionModel()->selectedRows().size(), 2);
  EXPECT_EQ(document()->selection(), QSet<TrackId>({7, 25}));
}

TEST_F(Workspace, WheelZoomKeepsThePointUnderTheCursor) {
  ImageView* view = imageView(View::kLeft);
  const QPoint cursor(view->viewport()->width() / 3, view->viewport()->height() / 3);
  const QPointF before = view->mapToScene(cursor);
  const double zoom = view->zoom();
  view->zoomBy(2.0, cursor);
  EXPECT_NEAR(view->zoom(), 2 * zoom, 1e-9);
  const QPointF after = view->mapToScene(cursor);
  EXPECT_LT(std::hypot(after.x() - before.x(), after.y() - before.y()), 1.0 / view->zoom() + 1e-6);
  view->zoomOneToOne();
  EXPECT_DOUBLE_EQ(view->zoom(), 1.0);
  // Synced zoom follows.
  window_->stereoViews()->setSyncZoom(true);
  view->zoomBy(1.5, cursor);
  EXPECT_DOUBLE_EQ(imageView(View::kRight)->zoom(), view->zoom());
  view->fitToWindow();
  EXPECT_DOUBLE_EQ(imageView(View::kRight)->zoom(), view->zoom());
}

TEST_F(Workspace, BadCalibrationShowsAnErrorAndChangesNothing) {
  QTemporaryDir dir;
  const QString path = dir.filePath("broken-rig.yml");
  std::ofstream(path.toStdString()) << "%YAML:1.0\n---\nunits: \"m\"\ncameras:\n   - name: left\n"
                                       "     image_width: 800\n";
  const StereoRig before = *document()->rig();
  const QSet<TrackId> selection = {3};
  document()->setSelection(selection);
  QSignalSpy rig_changed(document(), &Document::rigChanged);
  EXPECT_FALSE(window_->openCalibration(path));
  EXPECT_EQ(rig_changed.count(), 0);
  EXPECT_EQ(document()->rig()->left.K, before.left.K);
  EXPECT_EQ(document()->rig()->right.dist, before.right.dist);
  EXPECT_EQ(document()->tracks().size(), static_cast<size_t>(kTracks));
  EXPECT_EQ(document()->selection(), selection);
  auto* box = window_->findChild<QMessageBox*>("ErrorDialog");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("broken-rig.yml")) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains("Nothing was changed"));
  box->close();
  QTest::qWait(20);

  // A missing tracks file, likewise.
  EXPECT_FALSE(window_->openTracks(dir.filePath("missing.csv")));
  EXPECT_EQ(document()->tracks().size(), static_cast<size_t>(kTracks));
  box = window_->findChild<QMessageBox*>("ErrorDialog");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("missing.csv"));
  box->close();
}

TEST_F(Workspace, ColourBySpeedAndTimeWindow) {
  TrackDisplay* display = window_->trackDisplay();
  display->setTimeWindow(3);
  // Tracks present within 10 +- 3 with at least two points there.
  EXPECT_EQ(display->lineCount(), kTracks);
  document()->setCurrentFrame(2);
  int expected = 0;
  for (const Track& track : document()->tracks().tracks()) {
    int points = 0;
    for (const TrackPoint& p : track.points) points += std::abs(p.frame - 2) <= 3;
    expected += points >= 2;
  }
  EXPECT_EQ(display->lineCount(), expected);
  EXPECT_LT(expected, kTracks);
  display->setTimeWindow(0);
  EXPECT_EQ(display->lineCount(), kTracks);
  display->setColorMode(TrackDisplay::ColorMode::kBySpeed);
  window_->sceneView()->requestRender();
  QTest::qWait(50);
  EXPECT_GT(window_->sceneView()->grabFramebuffer().width(), 0);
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
