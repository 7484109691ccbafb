// The default window at 1280x800, in English, German and Chinese: the image
// views are wide enough to work in, no label is cut below its text, and the
// Reconstruct panel shows every field whole (issue 22).
#include "app/language.h"
#include "app/main_window.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/panels/options_form.h"
#include "widgets/panels/reconstruction_options_panel.h"
#include "widgets/scene/scene_view.h"
#include "widgets/scene/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QScrollArea>
#include <QSettings>
#include <QTest>
#include <gtest/gtest.h>

#include <memory>

namespace swarmtrack {
namespace {

// Labels on screen in `root` whose width is below what their text needs.
QStringList CutLabels(const QWidget* root) {
  QStringList cut;
  for (const QLabel* label : root->findChildren<QLabel*>()) {
    if (!label->isVisible() || label->text().isEmpty() || label->wordWrap()) continue;
    // Tabified docks that are not raised keep their widgets out of sight.
    if (label->visibleRegion().isEmpty()) continue;
    if (label->width() < label->sizeHint().width()) {
      QString where;
      for (const QWidget* w = label->parentWidget(); w; w = w->parentWidget()) {
        if (!w->objectName().isEmpty()) {
          where = w->objectName();
          break;
        }
      }
      cut << QString("'%1' in %2 (%3 < %4 px)")
                 .arg(label->text(), where)
                 .arg(label->width())
                 .arg(label->sizeHint().width());
    }
  }
  return cut;
}

class Layout : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    InstallTranslators(GetParam());
    // The default layout, not one a previous test saved.
    QSettings().remove("mainWindow");
    window_ = std::make_unique<MainWindow>();
    window_->resize(1280, 800);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    fixture_ = MakeHelixFixture(30, 20, true);
    LoadFixture(fixture_, window_->document());
    QTest::qWait(200);
  }
  void TearDown() override {
    window_.reset();
    InstallTranslators("en");
  }

  std::unique_ptr<MainWindow> window_;
  GuiFixture fixture_;
};

TEST_P(Layout, TheDefaultWindowLeavesRoomForTheImageViewsAndCutsNoLabel) {
  ASSERT_EQ(window_->size(), QSize(1280, 800));
  for (View view : {View::kLeft, View::kRight}) {
    const ImageView* image = window_->stereoViews()->imageView(view);
    EXPECT_GE(image->width(), 400) << "image view " << static_cast<int>(view);
    EXPECT_GE(image->height(), 300) << "image view " << static_cast<int>(view);
  }
  EXPECT_GE(window_->sceneView()->width(), 300);
  EXPECT_GE(window_->sceneView()->height(), 200);
  const QStringList cut = CutLabels(window_.get());
  EXPECT_TRUE(cut.isEmpty()) << cut.join("\n").toStdString();
}

TEST_P(Layout, TheReconstructPanelShowsEveryFieldWhole) {
  window_->findChild<QAction*>("ReconstructAction")->trigger();
  QTest::qWait(200);
  auto* panel = window_->findChild<ReconstructionOptionsPanel*>();
  ASSERT_NE(panel, nullptr);
  ASSERT_TRUE(panel->isVisible());
  auto* scroll = panel->findChild<QScrollArea*>("OptionsScroll");
  ASSERT_NE(scroll, nullptr);
  const QRect viewport = scroll->viewport()->rect();
  EXPECT_LE(panel->form()->width(), viewport.width()) << "nothing scrolls off to the right";
  for (const QString& key : panel->form()->keys()) {
    QWidget* editor = panel->form()->field(key);
    const QRect in_viewport(editor->mapTo(scroll->viewport(), QPoint(0, 0)), editor->size());
    EXPECT_LE(in_viewport.right(), viewport.right()) << key.toStdString();
    EXPECT_GE(editor->width(), editor->minimumSizeHint().width()) << key.toStdString();
  }
  const QStringList cut = CutLabels(panel);
  EXPECT_TRUE(cut.isEmpty()) << cut.join("\n").toStdString();
}

INSTANTIATE_TEST_SUITE_P(Languages, Layout, ::testing::Values("en", "de", "zh_CN"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return QString(info.param).remove('_').toStdString();
                         });

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  swarmtrack::VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackTests");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
