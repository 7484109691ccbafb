// Background runs from the GUI (issue 7 item 6): a reconstruction from the
// Reconstruct panel completes and its tracks replace the document's as one
// undoable step; a cancelled run keeps the earlier tracks; the event loop
// keeps answering while the worker runs; invalid options disable Run; a
// frame-range re-run leaves verified tracks alone; Detect fills the
// document's detections.
#include "app/main_window.h"
#include "app/run_actions.h"
#include "core/io/video_source.h"
#include "core/simulation/simulation_folder.h"
#include "core/simulation/simulator.h"
#include "core/tracks/track_edits.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/panels/detection_options_panel.h"
#include "widgets/panels/reconstruction_options_panel.h"
#include "widgets/panels/run_progress_widget.h"
#include "widgets/panels/track_table_model.h"
#include "widgets/panels/track_table_panel.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace swarmtrack {
namespace {

constexpr int kTracks = 16;
constexpr int kFrames = 40;

class RunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    // Small: under Xvfb's software OpenGL every repaint composes the whole
    // window, and on a busy machine a large one takes ~100 ms by itself.
    window_->resize(900, 650);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    fixture_ = MakeHelixFixture(kTracks, kFrames, false);
    LoadFixture(fixture_, document());
  }

  Document* document() const { return window_->document(); }
  RunActions* runs() const { return window_->runActions(); }
  ReconstructionOptionsPanel* panel() const { return runs()->reconstructionPanel(); }
  QLineEdit* field(const char* key) const {
    return qobject_cast<QLineEdit*>(panel()->form()->field(key));
  }
  static void Retype(QLineEdit* edit, const QString& text) {
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Delete);
    QTest::keyClicks(edit, text);
  }

  // Clicks Run in the Reconstruct panel and waits for the end; returns the status.
  RunStatus RunFromPanel() {
    QSignalSpy finished(runs(), &RunActions::runFinished);
    runs()->reconstructAction()->trigger();
    EXPECT_TRUE(runs()->reconstructionDock()->isVisible());
    EXPECT_TRUE(panel()->runButton()->isEnabled())
        << panel()->form()->problems().join("; ").toStdString();
    QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
    EXPECT_TRUE(runs()->isRunning());
    EXPECT_TRUE(finished.wait(60000));
    return finished.isEmpty() ? RunStatus::kFailed
                              : finished.front().front().value<swarmtrack::RunStatus>();
  }

  std::unique_ptr<MainWindow> window_;
  GuiFixture fixture_;
};

TEST_F(RunTest, ReconstructionCompletesAsOneUndoableStepWhileTheEventLoopAnswers) {
  // A 20 ms timer while the worker runs: the GUI thread must never stall
  // 100 ms. Ticks count from the start of the run to the worker's end
  // (applying the result afterwards is one step, measured apart).
  QElapsedTimer clock;
  clock.start();
  qint64 last = -1, worst_gap = 0;
  int ticks = 0;
  QTimer timer;
  timer.setInterval(20);
  QObject::connect(runs(), &RunActions::runStarted, [&] { last = clock.elapsed(); });
  QObject::connect(&timer, &QTimer::timeout, [&] {
    if (!runs()->isRunning()) return;
    const qint64 now = clock.elapsed();
    if (last >= 0) worst_gap = std::max(worst_gap, now - last);
    last = now;
    ++ticks;
  });
  bool saw_progress = false;
  QObject::connect(runs(), &RunActions::progress, [&](const QString& stage, qint64, qint64 total) {
    saw_progress = saw_progress || (stage == "reconstruct" && total == kFrames &&
                                    runs()->progressWidget()->isVisible());
  });
  timer.start();
  const RunStatus status = RunFromPanel();
  timer.stop();
  ASSERT_EQ(status, RunStatus::kSuccess);
  EXPECT_TRUE(saw_progress) << "the status bar showed no frame progress";
  EXPECT_FALSE(runs()->progressWidget()->isVisible());
  EXPECT_GT(ticks, 3);
  EXPECT_LT(worst_gap, 100) << "the event loop stalled during the run";

  // The result: every helix found again, with sub-pixel reprojection errors.
  const TrackSet result = document()->tracks();
  EXPECT_NE(result, fixture_.tracks);
  EXPECT_GE(result.size(), static_cast<size_t>(kTracks));
  EXPECT_LE(result.size(), static_cast<size_t>(kTracks + 4));
  EXPECT_GT(result.PointCount(), fixture_.tracks.PointCount() * 9 / 10);
  TrackTableModel* model = window_->trackTable()->model();
  ASSERT_EQ(model->rowCount(), static_cast<int>(result.size()));
  for (int row = 0; row < model->rowCount(); ++row) {
    const double error = model->summary(row).mean_reprojection_error;
    EXPECT_LT(error, 0.5) << "row " << row;  // NaN fails too
    EXPECT_FALSE(model->data(model->index(row, TrackTableModel::kMeanReprojectionError))
                     .toString()
                     .isEmpty());
  }

  // One undo step: undo gives the earlier tracks exactly, redo the result.
  QUndoStack* undo = document()->undoStack();
  ASSERT_EQ(undo->count(), 1);
  undo->undo();
  EXPECT_EQ(document()->tracks(), fixture_.tracks);
  EXPECT_EQ(model->rowCount(), kTracks);
  undo->redo();
  EXPECT_EQ(document()->tracks(), result);
}

// Issue 25: a run that clearly went wrong says so in a panel that stays until
// dismissed. Faint false blobs (as compression artefacts give) outnumber the
// objects: the Run Checks dock lists the warning with its likely cause.
TEST_F(RunTest, ARunThatWentWrongShowsItsWarningsUntilDismissed) {
  QDockWidget* checks = runs()->runChecksDock();
  ASSERT_NE(checks, nullptr);
  ASSERT_EQ(RunFromPanel(), RunStatus::kSuccess);
  EXPECT_FALSE(checks->isVisible()) << "a clean run has nothing to warn about";

  std::mt19937 rng(25);
  std::uniform_real_distribution<double> position(10.0, 790.0);
  for (View view : {View::kLeft, View::kRight}) {
    DetectionSequence detections = document()->detections(view);
    for (auto& frame : detections.frames) {
      for (int i = 0; i < 3 * kTracks; ++i) {
        frame.push_back({position(rng), position(rng), 4, 0.02, false});  // faint specks
      }
    }
    document()->loadDetections(view, std::move(detections));
  }
  ASSERT_EQ(RunFromPanel(), RunStatus::kSuccess);
  ASSERT_TRUE(checks->isVisible());
  auto* text = checks->findChild<QLabel*>("RunChecksText");
  ASSERT_NE(text, nullptr);
  EXPECT_TRUE(text->text().contains("more blobs per frame in the left camera"))
      << text->text().toStdString();
  EXPECT_TRUE(text->text().contains("Noise factor")) << text->text().toStdString();
  // It stays: a few seconds later, and after other work, until Dismiss.
  QTest::qWait(200);
  EXPECT_TRUE(checks->isVisible());
  QTest::mouseClick(checks->findChild<QPushButton*>("RunChecksDismiss"), Qt::LeftButton);
  EXPECT_FALSE(checks->isVisible());
}

TEST_F(RunTest, CancelledRunKeepsTheEarlierTracksAndStopsWithinASecond) {
  ASSERT_EQ(RunFromPanel(), RunStatus::kSuccess);
  const TrackSet earlier = document()->tracks();
  const int steps = document()->undoStack()->count();

  QSignalSpy finished(runs(), &RunActions::runFinished);
  QElapsedTimer since_cancel;
  QObject::connect(runs(), &RunActions::progress, [&](const QString& stage, qint64 done, qint64) {
    if (stage != "reconstruct" || done < 2 || since_cancel.isValid()) return;
    since_cancel.start();
    runs()->cancelAction()->trigger();  // the progress widget's Cancel button
  });
  EXPECT_TRUE(runs()->startReconstructionFromPanel());
  EXPECT_TRUE(runs()->cancelAction()->isEnabled());
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_TRUE(since_cancel.isValid()) << "the run ended before it could be cancelled";
  EXPECT_LT(since_cancel.elapsed(), 1000);
  EXPECT_EQ(finished.front().front().value<swarmtrack::RunStatus>(), RunStatus::kCancelled);
  EXPECT_EQ(document()->tracks(), earlier);
  EXPECT_EQ(document()->undoStack()->count(), steps);
  EXPECT_FALSE(runs()->cancelAction()->isEnabled());
  EXPECT_TRUE(panel()->runButton()->isEnabled());
}

TEST_F(RunTest, AFullRerunAsksBeforeReplacingEditsMadeByHand) {
  ASSERT_EQ(RunFromPanel(), RunStatus::kSuccess);
  EXPECT_EQ(RunActions::HandEditsSinceLastRun(document()->undoStack()), 0);
  const TrackId id = document()->tracks().tracks().front().id;
  const FrameIndex first = document()->tracks().tracks().front().FirstFrame();
  ASSERT_FALSE(document()->editTracks(
      [&] { return DeletePoints(document()->tracks(), id, first, first); }, "Delete a point"));
  ASSERT_EQ(RunActions::HandEditsSinceLastRun(document()->undoStack()), 1);
  const TrackSet edited = document()->tracks();

  // Cancel: nothing starts, the edit stays.
  QString asked;
  AnswerNextModal([&asked](QWidget* modal) {
    asked = modal->objectName();
    qobject_cast<QMessageBox*>(modal)->button(QMessageBox::Cancel)->click();
  });
  EXPECT_FALSE(runs()->startReconstructionFromPanel());
  EXPECT_EQ(asked, "ReplaceEditsDialog");
  EXPECT_FALSE(runs()->isRunning());
  EXPECT_EQ(document()->tracks(), edited);

  // Reconstruct: the run replaces the tracks, and Undo brings the edited ones back.
  QSignalSpy finished(runs(), &RunActions::runFinished);
  AnswerNextModal(
      [](QWidget* modal) { modal->findChild<QPushButton*>("ReconstructButton")->click(); });
  ASSERT_TRUE(runs()->startReconstructionFromPanel());
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_EQ(RunActions::HandEditsSinceLastRun(document()->undoStack()), 0);
  document()->undoStack()->undo();
  EXPECT_EQ(document()->tracks(), edited);
}

TEST_F(RunTest, InvalidOptionsAreMarkedAndDisableRun) {
  runs()->reconstructAction()->trigger();
  QPushButton* run = panel()->runButton();
  ASSERT_TRUE(run->isEnabled());
  QLineEdit* gate = field("epipolar_threshold_px");
  ASSERT_NE(gate, nullptr);

  Retype(gate, "-2");
  EXPECT_FALSE(run->isEnabled());
  EXPECT_TRUE(gate->styleSheet().contains("#ffd0d0"));
  EXPECT_TRUE(gate->toolTip().contains("epipolar_threshold_px")) << gate->toolTip().toStdString();
  EXPECT_EQ(panel()->form()->fieldProblems("epipolar_threshold_px").size(), 1);
  EXPECT_TRUE(panel()->form()->fieldProblems("num_configurations").isEmpty());

  Retype(gate, "abc");
  EXPECT_FALSE(run->isEnabled());
  EXPECT_TRUE(gate->toolTip().contains("not a number"));

  Retype(gate, "4.5");
  EXPECT_TRUE(run->isEnabled());
  EXPECT_TRUE(gate->styleSheet().isEmpty());
  EXPECT_DOUBLE_EQ(document()->reconstructionOptions().joint.epipolar_threshold_px, 4.5);

  // A range that ends before it starts marks the field that was changed.
  auto* frames = qobject_cast<QComboBox*>(panel()->form()->field("frames"));
  frames->setCurrentIndex(1);
  Retype(field("range_first"), "30");
  Retype(field("range_last"), "10");
  EXPECT_FALSE(run->isEnabled());
  EXPECT_FALSE(panel()->form()->fieldProblems("range_last").isEmpty());
  Retype(field("range_last"), "35");
  EXPECT_TRUE(run->isEnabled());
  EXPECT_EQ(panel()->range().first, 30);
  EXPECT_EQ(panel()->range().last, 35);

  // A 3D motion model needs a metric rig.
  StereoRig weak = fixture_.rig;
  weak.weak = true;
  document()->setRig(weak, "weak.yml");
  EXPECT_FALSE(run->isEnabled());
  EXPECT_FALSE(panel()->form()->fieldProblems("kinetic_model").isEmpty());
}

TEST_F(RunTest, BaselineMethodsDisableTheJointMethodsFields) {
  runs()->reconstructAction()->trigger();
  auto* method = qobject_cast<QComboBox*>(panel()->form()->field("method"));
  ASSERT_NE(method, nullptr);
  const auto enabled = [&](const char* key) { return panel()->form()->field(key)->isEnabled(); };
  const QStringList keys = panel()->form()->keys();
  ASSERT_TRUE(keys.contains("reverse_start_frames"));
  for (int choice : {1, 0}) {  // RT, then joint again
    method->setCurrentIndex(choice);
    const bool joint = choice == 0;
    for (const char* key : {"kinetic_model", "epipolar_threshold_px", "reverse_start_frames",
                            "refine_depth", "bridge_max_gap", "num_threads"}) {
      EXPECT_EQ(enabled(key), joint) << key;
    }
    // The run's own fields do not depend on the method.
    EXPECT_TRUE(enabled("method"));
    EXPECT_TRUE(enabled("frames"));
  }
}

TEST_F(RunTest, PanelsAndTheProjectParametersStayEqual) {
  runs()->reconstructAction()->trigger();
  QLineEdit* gate = field("epipolar_threshold_px");
  ASSERT_NE(gate, nullptr);
  // A valid edit reaches the Document, which is what a project saves.
  Retype(gate, "3.25");
  EXPECT_DOUBLE_EQ(document()->reconstructionOptions().joint.epipolar_threshold_px, 3.25);
  // An invalid one does not: the project keeps the last valid value.
  Retype(gate, "-1");
  EXPECT_DOUBLE_EQ(document()->reconstructionOptions().joint.epipolar_threshold_px, 3.25);
  // Parameters set on the Document (an opened project) show in the panels.
  ReconstructionRunOptions run = document()->reconstructionOptions();
  run.joint.epipolar_threshold_px = 2.75;
  document()->setReconstructionOptions(run);
  EXPECT_EQ(gate->text(), "2.75");
  EXPECT_TRUE(panel()->runButton()->isEnabled());
  DetectionOptions detection = document()->detectionOptions();
  detection.min_area = detection.min_area + 3;
  document()->setDetectionOptions(detection);
  auto* min_area = runs()->detectionPanel()->form()->findChild<QLineEdit*>("min_area");
  ASSERT_NE(min_area, nullptr);
  EXPECT_EQ(min_area->text(), QString::number(detection.min_area));
  // Run is impossible without a calibration, but a valid option is still
  // the project's (the form's problems are not all the options' own).
  document()->replaceContents(DocumentContents());
  Retype(gate, "3.5");
  EXPECT_FALSE(panel()->runButton()->isEnabled());
  EXPECT_DOUBLE_EQ(document()->reconstructionOptions().joint.epipolar_threshold_px, 3.5);
  // Defaults is an edit like any other: the Document takes the defaults.
  runs()->detectionPanel()->form()->resetToDefaults();
  EXPECT_EQ(document()->detectionOptions().min_area, DetectionOptions().min_area);
}

TEST_F(RunTest, RangeRerunKeepsVerifiedTracksAndPointsOutsideTheRange) {
  TrackSet tracks = fixture_.tracks;
  for (TrackPoint& point : tracks.Find(4)->points) point.flags |= kFlagVerified;
  document()->loadTracks(tracks);
  RangeRerunOptions range;
  range.first = 10;
  range.last = 25;
  QSignalSpy finished(runs(), &RunActions::runFinished);
  ASSERT_TRUE(
      runs()->startReconstruction(ReconstructionRunOptions(), range, false, DetectionOptions()));
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_EQ(finished.front().front().value<swarmtrack::RunStatus>(), RunStatus::kSuccess);
  const TrackSet& after = document()->tracks();
  ASSERT_NE(after.Find(4), nullptr);
  EXPECT_EQ(*after.Find(4), *tracks.Find(4));
  for (const Track& track : tracks.tracks()) {
    if (track.id == 4) continue;
    const Track* kept = after.Find(track.id);
    ASSERT_NE(kept, nullptr) << "track " << track.id;
    for (const TrackPoint& point : kept->points) {
      EXPECT_TRUE(point.frame < 10 || point.frame > 25);
      EXPECT_EQ(point, *track.At(point.frame));
    }
  }
  // The new tracks lie in the range and never use track 4's detections.
  int new_tracks = 0;
  for (const Track& track : after.tracks()) {
    if (track.id < kTracks) continue;
    ++new_tracks;
    EXPECT_GE(track.FirstFrame(), 10);
    EXPECT_LE(track.LastFrame(), 25);
    for (const TrackPoint& point : track.points) {
      const TrackPoint* verified = tracks.Find(4)->At(point.frame);
      if (verified && point.left_index >= 0) {
        EXPECT_NE(point.left_index, verified->left_index);
      }
    }
  }
  EXPECT_GE(new_tracks, kTracks - 1);
}

TEST(RunTitleTest, ASimulationFolderShowsTheResultAfterARunAndKeepsItsGroundTruth) {
  SimulationOptions options;
  options.num_objects = 8;
  options.frames = 20;
  options.seed = 2;
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  ASSERT_EQ(WriteSimulationFolder(dir.path().toStdString(), Simulate(options), options),
            RunStatus::kSuccess);
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openSimulationFolder(dir.path()));
  EXPECT_TRUE(window.windowTitle().contains("ground truth"));
  const TrackSet truth = window.document()->groundTruth();
  ASSERT_FALSE(truth.empty());
  QSignalSpy finished(window.runActions(), &RunActions::runFinished);
  ASSERT_TRUE(window.runActions()->reconstructWithDefaults());
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_FALSE(window.windowTitle().contains("ground truth")) << window.windowTitle().toStdString();
  EXPECT_NE(window.document()->tracks(), truth);
  EXPECT_EQ(window.document()->groundTruth(), truth);
}

TEST(RunDetectTest, DetectFillsTheDocumentsDetections) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const GuiFixture fixture = MakeHelixFixture(6, 12, true);
  LoadFixture(fixture, window.document());
  window.document()->loadDetections(View::kLeft, {});
  window.document()->loadDetections(View::kRight, {});
  RunActions* runs = window.runActions();
  QSignalSpy finished(runs, &RunActions::runFinished);
  runs->detectAction()->trigger();
  EXPECT_TRUE(runs->detectionDock()->isVisible());
  QTest::mouseClick(runs->detectionPanel()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_EQ(finished.front().front().value<swarmtrack::RunStatus>(), RunStatus::kSuccess);
  for (View view : {View::kLeft, View::kRight}) {
    const DetectionSequence& found = window.document()->detections(view);
    const DetectionSequence& truth = view == View::kLeft ? fixture.left : fixture.right;
    ASSERT_EQ(found.frames.size(), truth.frames.size());
    EXPECT_EQ(found.TotalCount(), truth.TotalCount());
  }
}

// An image sequence with a corrupt frame: detection fails by default, and
// with "skip with a warning" it finishes and lists the frame in a warning.
TEST(RunDetectTest, UnreadableFrameFailsOrIsSkippedWithAWarning) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const GuiFixture fixture = MakeHelixFixture(6, 12, true);
  LoadFixture(fixture, window.document());
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  for (const char* side : {"left", "right"}) {
    const std::vector<cv::Mat>& images =
        std::string(side) == "left" ? fixture.left_images : fixture.right_images;
    QDir(dir.path()).mkpath(side);
    for (size_t k = 0; k < images.size(); ++k) {
      const QString file = dir.filePath(QStringLiteral("%1/%2.png").arg(side).arg(k));
      ASSERT_TRUE(cv::imwrite(file.toStdString(), images[k]));
    }
  }
  QFile(dir.filePath("left/5.png")).resize(40);
  window.document()->setFrameSources(OpenFrameSource(dir.filePath("left").toStdString()),
                                     OpenFrameSource(dir.filePath("right").toStdString()));
  RunActions* runs = window.runActions();
  QSignalSpy finished(runs, &RunActions::runFinished);
  DetectionOptions options = window.document()->detectionOptions();
  EXPECT_EQ(options.bad_frames, BadFramePolicy::kFail);
  ASSERT_TRUE(runs->startDetection(options));
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_EQ(finished.takeFirst().front().value<swarmtrack::RunStatus>(), RunStatus::kFailed);
  QString error;
  for (QMessageBox* box : window.findChildren<QMessageBox*>("ErrorDialog")) {
    error += box->text();
    box->close();
  }
  EXPECT_TRUE(error.contains("5.png")) << error.toStdString();

  options.bad_frames = BadFramePolicy::kSkip;
  ASSERT_TRUE(runs->startDetection(options));
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_EQ(finished.takeFirst().front().value<swarmtrack::RunStatus>(), RunStatus::kSuccess);
  const QList<QMessageBox*> warnings = window.findChildren<QMessageBox*>("SkippedFramesDialog");
  ASSERT_EQ(warnings.size(), 1);
  EXPECT_TRUE(warnings.front()->informativeText().contains("frame 5 (image '5.png')"))
      << warnings.front()->informativeText().toStdString();
  EXPECT_TRUE(window.document()->detections(View::kLeft).frames[5].empty());
  EXPECT_FALSE(window.document()->detections(View::kLeft).frames[4].empty());
  EXPECT_FALSE(window.document()->detections(View::kRight).frames[5].empty());
  warnings.front()->close();
}

// Issue 25, with real video: an MJPEG-encoded swarm, detected in the window
// with a threshold from the noise alone (3 grey levels, what 6 x sigma gave
// on such video before the detector learnt to tell artefacts from objects),
// gives several times more blobs than objects, and the Run Checks dock says
// so with the likely cause; the lossless frames with the default options
// give no warning (as in cli.reconstruct_command_test).
TEST(RunDetectTest, MjpegArtefactsAsBlobsShowAWarning) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  SimulationOptions options;
  options.num_objects = 80;
  options.frames = 16;
  options.seed = 5;
  options.render = true;
  const SimulationResult sim = Simulate(options);
  ASSERT_EQ(WriteSimulationFolder(dir.filePath("sim").toStdString(), sim, options),
            RunStatus::kSuccess);
  for (const char* side : {"left", "right"}) {
    const QString folder = dir.filePath(QStringLiteral("sim/%1").arg(side));
    const QStringList frames = QDir(folder).entryList({"*.png"}, QDir::Files, QDir::Name);
    ASSERT_EQ(frames.size(), options.frames);
    const cv::Mat first = cv::imread(QDir(folder).filePath(frames.front()).toStdString());
    cv::VideoWriter writer(dir.filePath(QStringLiteral("%1.avi").arg(side)).toStdString(),
                           cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 100.0, first.size(), true);
    ASSERT_TRUE(writer.isOpened());
    for (const QString& frame : frames) {
      writer << cv::imread(QDir(folder).filePath(frame).toStdString());
    }
  }
  MainWindow window;
  window.resize(900, 650);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openSimulationFolder(dir.filePath("sim")));  // the rig and the PNG frames
  RunActions* runs = window.runActions();
  QSignalSpy finished(runs, &RunActions::runFinished);
  // Tools > Reconstruct with "Detect blobs first", as a user runs it.
  const auto detect = [&](const QString& left, const QString& right,
                          const DetectionOptions& detection) {
    window.document()->setFrameSources(OpenFrameSource(left.toStdString()),
                                       OpenFrameSource(right.toStdString()));
    EXPECT_TRUE(runs->startReconstruction(ReconstructionRunOptions(), RangeRerunOptions(), true,
                                          detection));
    if (finished.isEmpty() && !finished.wait(120000)) {
      for (QMessageBox* box : window.findChildren<QMessageBox*>()) {
        ADD_FAILURE() << box->text().toStdString() << " " << box->informativeText().toStdString();
      }
      return RunStatus::kFailed;
    }
    return finished.takeFirst().front().value<swarmtrack::RunStatus>();
  };
  QDockWidget* checks = runs->runChecksDock();
  ASSERT_EQ(detect(dir.filePath("sim/left"), dir.filePath("sim/right"), DetectionOptions()),
            RunStatus::kSuccess);
  EXPECT_FALSE(checks->isVisible()) << "lossless frames have nothing to warn about";
  DetectionOptions noise_threshold;
  noise_threshold.threshold_mode = ThresholdMode::kAbsolute;
  noise_threshold.threshold = 3;
  ASSERT_EQ(detect(dir.filePath("left.avi"), dir.filePath("right.avi"), noise_threshold),
            RunStatus::kSuccess);
  ASSERT_TRUE(checks->isVisible());
  const QString text = checks->findChild<QLabel*>("RunChecksText")->text();
  EXPECT_TRUE(text.contains("compression artefacts")) << text.toStdString();
  EXPECT_TRUE(text.contains("Noise factor")) << text.toStdString();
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
