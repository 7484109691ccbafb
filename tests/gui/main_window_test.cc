// Starts the main window under X, grabs the 3D view and checks that the unit
// cube and the axes are drawn: the picture is neither black nor uniform.
#include "app/main_window.h"

#include "app/calibration_wizard.h"
#include "app/export_dialog.h"
#include "app/preferences_dialog.h"
#include "core/calibration/rig_io.h"
#include "core/geometry/protocol_rig.h"
#include "core/simulation/demo_dataset.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/scene/scene_view.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

struct ImageStats {
  int distinct_colors = 0;
  double mean_luma = 0;
  double bright_fraction = 0;  // pixels much lighter than the background
};

ImageStats Measure(const QImage& image) {
  ImageStats stats;
  QSet<QRgb> colors;
  double luma_sum = 0;
  int bright = 0;
  const int n = image.width() * image.height();
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb c = image.pixel(x, y);
      if (colors.size() < 10000) colors.insert(c);
      const double luma = 0.299 * qRed(c) + 0.587 * qGreen(c) + 0.114 * qBlue(c);
      luma_sum += luma;
      if (luma > 150) ++bright;
    }
  }
  stats.distinct_colors = colors.size();
  stats.mean_luma = n ? luma_sum / n : 0;
  stats.bright_fraction = n ? static_cast<double>(bright) / n : 0;
  return stats;
}

QImage GrabRendered(VtkViewWidget* view) {
  view->requestRender();
  for (int i = 0; i < 20; ++i) QTest::qWait(25);
  return view->grabFramebuffer();
}

TEST(MainWindow, SceneViewDrawsCubeAndAxes) {
  MainWindow window;
  window.resize(900, 700);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QImage image = GrabRendered(window.sceneView());
  ASSERT_FALSE(image.isNull());
  EXPECT_GT(image.width(), 100);
  const ImageStats stats = Measure(image);
  EXPECT_GT(stats.distinct_colors, 50) << "the view is uniform";
  EXPECT_GT(stats.mean_luma, 10) << "the view is black";
  // The cube's light edges and the coloured axes occupy some pixels, but few.
  EXPECT_GT(stats.bright_fraction, 0.0005);
  EXPECT_LT(stats.bright_fraction, 0.3);
}

TEST(MainWindow, TheDemoFolderIsTheCommandLines) {
  // One folder for `swarmtrack demo`, ./run and Help > Open Demo, wherever
  // the user's data folder is.
  const QByteArray saved = qgetenv("XDG_DATA_HOME");
  qputenv("XDG_DATA_HOME", "/data/home");
  EXPECT_EQ(MainWindow::demoDirectory().toStdString(), DefaultDemoDirectory());
  EXPECT_EQ(MainWindow::demoDirectory(), "/data/home/SwarmTrack/demo");
  if (saved.isEmpty()) {
    qunsetenv("XDG_DATA_HOME");
  } else {
    qputenv("XDG_DATA_HOME", saved);
  }
}

// Every label whose text has a mnemonic ('&' not doubled) but no buddy,
// where the '&' would show as it is ("F&ile:").
QStringList LiteralAmpersands(const QWidget* root) {
  QStringList found;
  for (const QLabel* label : root->findChildren<QLabel*>()) {
    if (label->textFormat() == Qt::RichText || Qt::mightBeRichText(label->text())) continue;
    const QString text = QString(label->text()).replace("&&", "");
    if (text.contains('&') && !label->buddy()) found << label->text();
  }
  return found;
}

TEST(MainWindow, NoLabelShowsALiteralAmpersand) {
  MainWindow window;
  EXPECT_EQ(LiteralAmpersands(&window), QStringList());
  ExportDialog export_dialog(true, true);
  EXPECT_EQ(LiteralAmpersands(&export_dialog), QStringList());
  CalibrationWizard wizard;
  EXPECT_EQ(LiteralAmpersands(&wizard), QStringList());
  PreferencesDialog preferences;
  EXPECT_EQ(LiteralAmpersands(&preferences), QStringList());
  // Dialogs built when they open.
  QStringList in_new_project = {"not shown"};
  AnswerNextModal([&in_new_project](QWidget* modal) {
    in_new_project = LiteralAmpersands(modal);
    qobject_cast<QDialog*>(modal)->reject();
  });
  window.findChild<QAction*>("NewProjectAction")->trigger();
  EXPECT_EQ(in_new_project, QStringList());
}

TEST(MainWindow, TheExportDialogSaysWhichDltdvFilesItWrites) {
  ExportDialog dialog(true, false);
  QComboBox* format = dialog.formatCombo();
  format->setCurrentIndex(format->findData(static_cast<int>(TracksFormat::kXypts)));
  dialog.pathEdit()->setText("/data/trial7_xypts.csv");
  EXPECT_FALSE(dialog.filesLabel()->isHidden());
  const QString text = dialog.filesLabel()->text();
  for (const char* name : {"trial7_xypts.csv", "trial7_xyzpts.csv", "trial7_xyzres.csv",
                           "trial7_offsets.csv", "trial7_track_ids.csv"}) {
    EXPECT_TRUE(text.contains(name)) << name << " in " << text.toStdString();
  }
  EXPECT_FALSE(text.contains("xypts_xypts")) << text.toStdString();
  format->setCurrentIndex(format->findData(static_cast<int>(TracksFormat::kCsv)));
  EXPECT_TRUE(dialog.filesLabel()->isHidden());
}

TEST(MainWindow, HasTheStandardMenus) {
  MainWindow window;
  QStringList titles;
  for (QAction* action : window.menuBar()->actions()) titles << action->text();
  EXPECT_EQ(titles, (QStringList{"&File", "&Edit", "&View", "T&racks", "&Tools", "&Help"}));
  EXPECT_TRUE(MainWindow::versionReport().contains("VTK 9."));
  EXPECT_TRUE(MainWindow::versionReport().contains("OpenCV 4."));
}

TEST(MainWindow, LoadsARigTheCalibrationWizardSaved) {
  MainWindow window;
  window.show();
  QAction* calibrate = window.findChild<QAction*>("CalibrateAction");
  ASSERT_NE(calibrate, nullptr);
  EXPECT_EQ(calibrate->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_K));
  calibrate->trigger();
  auto* wizard = window.findChild<CalibrationWizard*>("CalibrationWizard");
  ASSERT_NE(wizard, nullptr);
  EXPECT_TRUE(wizard->isVisible());
  // A saved rig the user wants in the project is loaded; one they do not is not.
  const std::string path = testing::TempDir() + "main_window_wizard_rig.yml";
  WriteRig(path, MakeProtocolRig());
  emit wizard->rigSaved(QString::fromStdString(path), false);
  EXPECT_EQ(window.document()->rig(), nullptr);
  emit wizard->rigSaved(QString::fromStdString(path), true);
  ASSERT_NE(window.document()->rig(), nullptr);
  EXPECT_EQ(window.document()->rigPath(), QString::fromStdString(path));
  wizard->close();  // deletes itself
}

TEST(VtkViewWidget, SurvivesFloatingDockAndResize) {
  QMainWindow window;
  window.resize(800, 600);
  auto* dock = new QDockWidget("3D", &window);
  auto* view = new SceneView(dock);
  dock->setWidget(view);
  window.addDockWidget(Qt::LeftDockWidgetArea, dock);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_GT(Measure(GrabRendered(view)).distinct_colors, 50);

  dock->setFloating(true);
  dock->move(window.geometry().right() + 20, window.geometry().top());
  dock->resize(400, 300);
  QTest::qWait(200);
  const QImage floating = GrabRendered(view);
  EXPECT_EQ(floating.width(), static_cast<int>(view->width() * view->devicePixelRatioF()));
  EXPECT_GT(Measure(floating).distinct_colors, 50) << "black after floating";

  dock->setFloating(false);
  QTest::qWait(200);
  EXPECT_GT(Measure(GrabRendered(view)).distinct_colors, 50) << "black after docking back";
}

TEST(VtkViewWidget, ClickWithoutDragEmitsClicked) {
  SceneView view;
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  QSignalSpy spy(&view, &VtkViewWidget::clicked);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(100, 50));
  ASSERT_EQ(spy.count(), 1);
  const qreal dpr = view.devicePixelRatioF();
  EXPECT_EQ(spy.at(0).at(0).toInt(), static_cast<int>(100 * dpr));
  EXPECT_EQ(spy.at(0).at(1).toInt(), static_cast<int>((300 - 50) * dpr - 1));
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
