#include "app/calibration_wizard.h"

#include "core/calibration/rig_io.h"
#include "core/io/video_source.h"
#include "core/simulation/board_images.h"
#include "widgets/document/document.h"
#include "widgets/image_views/annotated_image_widget.h"

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

StereoRig SmallRig() {
  StereoRig rig;
  rig.left = Camera::LookAt("left", 480, 360, 600.0, Eigen::Vector2d(239.5, 179.5),
                            Eigen::Vector3d(-0.1, 0, 0), Eigen::Vector3d(0, 0, 1.2),
                            Eigen::Vector3d(0, -1, 0));
  rig.right = Camera::LookAt("right", 480, 360, 610.0, Eigen::Vector2d(242.0, 178.0),
                             Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0, 1.2),
                             Eigen::Vector3d(0, -1, 0));
  rig.left.dist << -0.08, 0.02, 0, 0, 0;
  rig.UpdateFundamental();
  return rig;
}

BoardSpec TestBoard() {
  BoardSpec board;
  board.square_size = 0.03;
  return board;
}

// Closes the message box a page opens, so a test never blocks on it.
void CloseNextDialog() {
  QTimer::singleShot(300, [] {
    if (QWidget* dialog = QApplication::activeModalWidget()) dialog->close();
  });
}

class CalibrationWizardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("calibration_wizard_" +
            std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    poses_ = RandomBoardPoses(rig_, TestBoard(), 10, 30, 17);
    WriteBoardImageFolders(dir_.string(), rig_, TestBoard(), poses_, {}, 5);
  }
  void TearDown() override { fs::remove_all(dir_); }

  QString Folder(const char* camera) const {
    return QString::fromStdString((dir_ / camera).string());
  }

  // Fills the first page and goes to the views page; waits for the search.
  void SearchViews(CalibrationWizard* wizard) {
    wizard->setSources(Folder("left"), Folder("right"));
    wizard->setBoard(TestBoard());
    wizard->setFrameStep(1);
    wizard->show();
    wizard->next();
    ASSERT_EQ(wizard->currentId(), CalibrationWizard::kViewsPage);
    QTRY_VERIFY_WITH_TIMEOUT(!wizard->viewsPage()->isSearching(), 60000);
  }

  const StereoRig rig_ = SmallRig();
  std::vector<BoardPose> poses_;
  fs::path dir_;
};

TEST_F(CalibrationWizardTest, CalibratesShowsTheReportAndSavesTheRig) {
  CalibrationWizard wizard;
  SearchViews(&wizard);
  CalibrationViewsPage* views = wizard.viewsPage();
  ASSERT_EQ(views->viewTable()->rowCount(), 10);
  EXPECT_EQ(views->usableViewCount(), 10);
  EXPECT_TRUE(views->statusLabel()->text().contains("10"))
      << views->statusLabel()->text().toStdString();
  EXPECT_FALSE(views->preview(0)->image().isNull());
  EXPECT_FALSE(views->preview(1)->image().isNull());
  // Leaving a view out.
  views->viewTable()->item(2, 0)->setCheckState(Qt::Unchecked);
  EXPECT_FALSE(wizard.state().views.views[2].included);
  EXPECT_EQ(views->usableViewCount(), 9);
  EXPECT_TRUE(views->isComplete());

  QSignalSpy finished(&wizard, &CalibrationWizard::calibrationFinished);
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CalibrationWizard::kReportPage);
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
  EXPECT_TRUE(finished.at(0).at(0).toBool());
  ASSERT_TRUE(wizard.state().result.has_value());
  CalibrationReportPage* report = wizard.reportPage();
  const QString summary = report->summaryLabel()->text();
  EXPECT_TRUE(summary.contains("Stereo pair")) << summary.toStdString();
  EXPECT_TRUE(summary.contains("Held-out views")) << summary.toStdString();
  ASSERT_EQ(report->viewTable()->rowCount(), 10);
  EXPECT_EQ(report->viewTable()->item(2, 2)->text(), "excluded");
  EXPECT_EQ(report->chartBarCount(), 3 * 10);  // left, right and stereo bars per view
  EXPECT_TRUE(report->scaleCheckButton()->isEnabled());

  // Closing with an unsaved calibration asks first; Cancel keeps the wizard open.
  CloseNextDialog();
  wizard.reject();
  EXPECT_TRUE(wizard.isVisible());

  const QString rig_path = QString::fromStdString((dir_ / "out" / "rig.yml").string());
  fs::create_directories(dir_ / "out");
  report->pathEdit()->setText(rig_path);
  QSignalSpy saved(&wizard, &CalibrationWizard::rigSaved);
  wizard.accept();
  ASSERT_EQ(saved.count(), 1);
  EXPECT_EQ(saved.at(0).at(0).toString(), rig_path);
  EXPECT_TRUE(saved.at(0).at(1).toBool());
  const StereoRig rig = ReadRig(rig_path.toStdString());
  EXPECT_NEAR(rig.left.K(0, 0) / rig_.left.K(0, 0), 1.0, 0.01);
  EXPECT_NEAR(rig.Baseline() / rig_.Baseline(), 1.0, 0.01);
}

// Frames of one size, named like a user's video.
std::shared_ptr<FrameSource> Frames(const char* name, int width, int height) {
  return std::make_shared<MemoryFrameSource>(
      name, std::vector<cv::Mat>{cv::Mat(height, width, CV_8U, cv::Scalar(0))});
}

// Issue 25: "Use it in the current project" is checked only for a rig that
// fits the project's images, and the rig goes to the project's folder.
TEST_F(CalibrationWizardTest, UsesTheRigInTheProjectOnlyWhenItFitsItsImages) {
  Document project;
  project.setFrameSources(Frames("/data/left.avi", 640, 480), Frames("/data/right.avi", 640, 480));
  const QString folder = QString::fromStdString((dir_ / "project").string());
  fs::create_directories(dir_ / "project");
  // The project's own rig is rig.yml there: the new one does not replace it.
  std::ofstream(dir_ / "project" / "rig.yml") << "%YAML:1.0\n";
  CalibrationWizard wizard;
  wizard.setProject(&project, folder);
  SearchViews(&wizard);
  QSignalSpy finished(&wizard, &CalibrationWizard::calibrationFinished);
  wizard.next();
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
  ASSERT_TRUE(wizard.state().result.has_value());
  CalibrationReportPage* report = wizard.reportPage();
  EXPECT_EQ(report->pathEdit()->text(), QDir(folder).filePath("rig-2.yml"));

  // The board recordings are 480x360: the rig does not fit 640x480 videos.
  QCheckBox* use = report->useInProjectCheck();
  EXPECT_FALSE(use->isChecked());
  EXPECT_FALSE(use->isEnabled());
  EXPECT_FALSE(report->projectFitLabel()->isHidden());
  const QString note = report->projectFitLabel()->text();
  EXPECT_TRUE(
      note.contains("the left images '/data/left.avi' are 640x480 pixels but the rig expects "
                    "480x360"))
      << note.toStdString();

  // Images of the rig's size (the project changed while the wizard was open).
  project.setFrameSources(Frames("/data/left.avi", 480, 360), Frames("/data/right.avi", 480, 360));
  EXPECT_TRUE(use->isChecked());
  EXPECT_TRUE(use->isEnabled());
  EXPECT_TRUE(report->projectFitLabel()->isHidden());

  // Back to images it does not fit: saved, but not offered to the project.
  project.setFrameSources(Frames("/data/left.avi", 640, 480), Frames("/data/right.avi", 640, 480));
  EXPECT_FALSE(use->isChecked());
  QSignalSpy saved(&wizard, &CalibrationWizard::rigSaved);
  wizard.accept();
  ASSERT_EQ(saved.count(), 1);
  EXPECT_EQ(saved.at(0).at(0).toString(), QDir(folder).filePath("rig-2.yml"));
  EXPECT_FALSE(saved.at(0).at(1).toBool());
  EXPECT_TRUE(fs::exists(dir_ / "project" / "rig-2.yml"));
}

TEST_F(CalibrationWizardTest, ChecksTheScaleWithPickedPoints) {
  CalibrationWizard wizard;
  SearchViews(&wizard);
  QSignalSpy finished(&wizard, &CalibrationWizard::calibrationFinished);
  wizard.next();
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
  ASSERT_TRUE(wizard.state().result.has_value());

  ScaleCheckDialog dialog(&wizard.state());
  EXPECT_FALSE(dialog.picker(0)->image().isNull());
  // Corners 0 and 8 of the first board: 8 squares, 0.24 m apart.
  const BoardSpec board = TestBoard();
  for (int camera = 0; camera < 2; ++camera) {
    const std::vector<cv::Point2f> corners = ProjectBoard(rig_.camera(camera), board, poses_[0]);
    dialog.setPoint(camera, 0, QPointF(corners[0].x, corners[0].y));
    dialog.setPoint(camera, 1, QPointF(corners[8].x, corners[8].y));
  }
  EXPECT_EQ(dialog.picker(0)->markers().size(), 2);
  dialog.lengthSpin()->setValue(0.24);
  QPushButton* measure = nullptr;
  for (QPushButton* button : dialog.findChildren<QPushButton*>()) {
    if (button->text().contains("Measure")) measure = button;
  }
  ASSERT_NE(measure, nullptr);
  ASSERT_TRUE(measure->isEnabled());
  measure->click();
  const QString result = dialog.resultLabel()->text();
  EXPECT_TRUE(result.contains("off by")) << result.toStdString();
  // "off by X %": the calibrated rig measures 0.24 m within half a percent.
  const QString number = result.section("off by ", 1).section(' ', 0, 0);
  EXPECT_LT(std::abs(number.toDouble()), 0.5) << result.toStdString();
}

TEST_F(CalibrationWizardTest, CancelAndBackStopTheWorkAndKeepTheWizardUsable) {
  CalibrationWizard wizard;
  wizard.setSources(Folder("left"), Folder("right"));
  wizard.setBoard(TestBoard());
  wizard.setFrameStep(1);
  wizard.show();
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CalibrationWizard::kViewsPage);
  wizard.viewsPage()->cancelButton()->click();  // at once: the first of two chunks at most
  QTRY_VERIFY_WITH_TIMEOUT(!wizard.viewsPage()->isSearching(), 60000);
  EXPECT_TRUE(wizard.viewsPage()->statusLabel()->text().contains("Search stopped"))
      << wizard.viewsPage()->statusLabel()->text().toStdString();
  EXPECT_LT(wizard.viewsPage()->viewTable()->rowCount(), 10);

  // Back and Next search again, in full this time.
  wizard.back();
  wizard.next();
  QTRY_VERIFY_WITH_TIMEOUT(!wizard.viewsPage()->isSearching(), 60000);
  EXPECT_EQ(wizard.viewsPage()->viewTable()->rowCount(), 10);

  // Back while calibrating stops it; Next calibrates again and finishes.
  QSignalSpy finished(&wizard, &CalibrationWizard::calibrationFinished);
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CalibrationWizard::kReportPage);
  wizard.back();
  EXPECT_FALSE(wizard.reportPage()->isCalibrating());
  EXPECT_FALSE(wizard.state().result.has_value());
  wizard.next();
  QTRY_VERIFY_WITH_TIMEOUT(wizard.state().result.has_value(), 60000);
  EXPECT_TRUE(wizard.reportPage()->isComplete());
}

TEST_F(CalibrationWizardTest, RefusesMissingSourcesAndTooFewViews) {
  CalibrationWizard wizard;
  wizard.setSources(QString::fromStdString((dir_ / "missing").string()), Folder("right"));
  wizard.show();
  CloseNextDialog();
  wizard.next();
  EXPECT_EQ(wizard.currentId(), CalibrationWizard::kSourcesPage);
  EXPECT_FALSE(wizard.state().left);

  // A board size that does not match: no views, and Next stays disabled.
  BoardSpec wrong = TestBoard();
  wrong.columns = 7;
  wizard.setSources(Folder("left"), Folder("right"));
  wizard.setBoard(wrong);
  wizard.setFrameStep(3);
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CalibrationWizard::kViewsPage);
  QTRY_VERIFY_WITH_TIMEOUT(!wizard.viewsPage()->isSearching(), 60000);
  EXPECT_EQ(wizard.viewsPage()->usableViewCount(), 0);
  EXPECT_FALSE(wizard.viewsPage()->isComplete());
  EXPECT_TRUE(wizard.viewsPage()->statusLabel()->text().contains("At least 5"))
      << wizard.viewsPage()->statusLabel()->text().toStdString();
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
