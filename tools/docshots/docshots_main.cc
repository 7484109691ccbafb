// swarmtrack-docshots: stages and takes the screenshots of the documentation
// (docs/images) on the built-in demo. Not installed: the shipped window,
// `swarmtrack`, carries none of this.
#include "app/calibration_wizard.h"
#include "app/gui_main.h"
#include "app/main_window.h"
#include "app/project_actions.h"
#include "app/project_options.h"
#include "app/run_actions.h"
#include "widgets/document/document.h"
#include "widgets/panels/review_actions.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QTimer>

#include "tools/docshots/proofreading_stage.h"
#include <iostream>
#include <memory>

namespace swarmtrack {
namespace {

// Saves what `widget` shows to `path`; false, after saying so, when the
// file cannot be written.
bool SaveScreenshot(QWidget* widget, const QString& path) {
  if (widget->grab().save(path)) return true;
  std::cerr << "swarmtrack-docshots: cannot write the screenshot " << path.toStdString() << "\n";
  return false;
}

// Saves `widget` to `path` after `delay_ms` (the GL views need a few frames
// to render), then quits: with status 1 when the file cannot be written.
void GrabLater(QWidget* widget, const QString& path, int delay_ms) {
  QTimer::singleShot(delay_ms, widget,
                     [widget, path] { QApplication::exit(SaveScreenshot(widget, path) ? 0 : 1); });
}

// Shows `id` as hovered in the left view at `frame`, and selected.
void HoverTrack(Document* document, TrackId id, FrameIndex frame) {
  const Track* track = document->tracks().Find(id);
  const TrackPoint* point = track ? track->At(frame) : nullptr;
  if (!point || !point->HasLeft()) return;
  HoverTarget hover;
  hover.kind = HoverTarget::Kind::kTrack;
  hover.view = View::kLeft;
  hover.track = id;
  hover.pixel = QPointF(point->left.x(), point->left.y());
  document->setSelection({id});
  document->setHover(hover);
}

int Run(int argc, char** argv) {
  if (!PrepareGui("swarmtrack-docshots")) return 1;
  QApplication app(argc, argv);
  NameApplication();

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Stages and takes the documentation's screenshots of the SwarmTrack window.");
  parser.addHelpOption();
  const GuiOptions gui;
  gui.addTo(&parser);
  AddProjectOptions(&parser);
  AddProofreadingOptions(&parser);
  const QCommandLineOption screenshot(
      "screenshot", "Save the window to <file> once it is staged, then quit.", "file");
  const QCommandLineOption frame("frame", "Show frame <n> once the demo is open.", "n");
  const QCommandLineOption speed_colors("color-by-speed", "Colour the 3D tracks by speed.");
  const QCommandLineOption hover_track("hover-track",
                                       "Show track <id> as hovered in the left view.", "id");
  const QCommandLineOption statistics("statistics", "Raise the statistics dock.");
  const QCommandLineOption tracks_file("tracks",
                                       "Open the tracks CSV <file> once the demo is open.", "file");
  const QCommandLineOption review("review", "Show the review queue and go to its first item.");
  const QCommandLineOption review_kind(
      "review-kind", "With --review: go to the first item of <kind>, e.g. \"close approach\".",
      "kind");
  const QCommandLineOption evaluate("evaluate",
                                    "Show the evaluation and go to the first track with an error.");
  const QCommandLineOption mid_run(
      "screenshot-mid-run",
      "With --reconstruct-demo: take the screenshot once <percent> % of the frames are "
      "reconstructed, then cancel and quit.",
      "percent");
  const QCommandLineOption calibration_wizard(
      "calibration-wizard",
      "Open the calibration wizard on <dir>/left and <dir>/right (as `swarmtrack simulate "
      "--board-views` writes them) with a 9x6 board of 0.08 m squares, and go through it to "
      "the report; the screenshot shows the wizard once the report shows.",
      "dir");
  const QCommandLineOption calibration_views("calibration-views",
                                             "With --calibration-wizard, stop at the views page.");
  for (const QCommandLineOption* option :
       {&screenshot, &frame, &speed_colors, &hover_track, &statistics, &tracks_file, &review,
        &review_kind, &evaluate, &mid_run, &calibration_wizard, &calibration_views}) {
    parser.addOption(*option);
  }
  parser.process(app);
  if (!parser.isSet(screenshot)) {
    std::cerr << "swarmtrack-docshots: --screenshot FILE is required\n";
    return 2;
  }
  const QString path = parser.value(screenshot);
  if (!gui.installLanguage(parser)) return 2;

  MainWindow window;
  window.resize(1600, 1000);
  window.projectActions()->setPromptOnClose(false);
  window.show();
  if (!ApplyProofreadingOptions(parser, &window)) return 2;
  if (!ApplyProjectOptions(parser, &window)) return 2;
  if (!gui.apply(parser, &window)) return 2;

  if (parser.isSet(speed_colors)) {
    if (QAction* action = window.findChild<QAction*>("ColorBySpeedAction")) {
      action->setChecked(true);
    }
  }
  if (parser.isSet(statistics)) {
    // The statistics alone in the right dock area, wide enough to read.
    if (QDockWidget* table = window.findChild<QDockWidget*>("TrackTableDock")) table->hide();
    window.statisticsDock()->show();
    window.statisticsDock()->raise();
    window.resizeDocks({window.statisticsDock()}, {620}, Qt::Horizontal);
  }
  const auto take_screenshot = [&window, path] { GrabLater(&window, path, 1500); };

  if (parser.isSet(calibration_wizard)) {
    const QDir folder(parser.value(calibration_wizard));
    CalibrationWizard* wizard = window.showCalibrationWizard();
    wizard->setSources(folder.filePath("left"), folder.filePath("right"));
    BoardSpec board;
    board.square_size = 0.08;
    wizard->setBoard(board);
    const bool views_only = parser.isSet(calibration_views);
    const auto grab = [wizard, path] { GrabLater(wizard, path, 500); };
    if (views_only) {
      QObject::connect(wizard, &CalibrationWizard::searchFinished, wizard, grab);
    } else {
      QObject::connect(wizard, &CalibrationWizard::calibrationFinished, wizard, grab);
    }
    wizard->setAutoAdvance(
        true, views_only ? CalibrationWizard::kViewsPage : CalibrationWizard::kReportPage);
    return ExecGui(app);
  }
  if (!parser.isSet(gui.open_demo) && !parser.isSet(gui.reconstruct_demo)) {
    take_screenshot();
    return ExecGui(app);
  }

  RunActions* runs = window.runActions();
  const bool reconstructing = parser.isSet(gui.reconstruct_demo);
  if (reconstructing && parser.isSet(mid_run)) {
    const qint64 percent = parser.value(mid_run).toLongLong();
    auto taken = std::make_shared<bool>(false);
    QObject::connect(
        runs, &RunActions::progress, &window,
        [&window, runs, percent, path, taken](const QString& stage, qint64 done, qint64 total) {
          if (*taken || stage != "reconstruct" || total <= 0 || 100 * done < percent * total) {
            return;
          }
          *taken = true;
          const bool saved = SaveScreenshot(&window, path);
          runs->cancel();
          QApplication::exit(saved ? 0 : 1);
        });
  } else if (reconstructing) {
    QObject::connect(runs, &RunActions::runFinished, &window, take_screenshot);
  }
  const int start_frame = parser.value(frame).toInt();
  // After GuiOptions' own handler, which starts the demo's reconstruction.
  QObject::connect(&window, &MainWindow::demoOpened, &window, [&, start_frame](bool ok) {
    if (!ok) {
      QApplication::exit(1);
      return;
    }
    Document* document = window.document();
    document->setCurrentFrame(start_frame);
    if (parser.isSet(tracks_file)) window.openTracks(parser.value(tracks_file));
    if (parser.isSet(hover_track)) {
      HoverTrack(document, parser.value(hover_track).toLongLong(), start_frame);
    }
    if (reconstructing) {
      if (!runs->isRunning()) take_screenshot();  // the run could not start: show why
    } else if (parser.isSet(review)) {
      window.reviewActions()->reviewFirstItem(640, parser.value(review_kind), take_screenshot);
    } else if (parser.isSet(evaluate)) {
      window.reviewActions()->evaluateFirstError(640, take_screenshot);
    } else {
      take_screenshot();
    }
  });
  return ExecGui(app);
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) { return swarmtrack::Run(argc, argv); }
