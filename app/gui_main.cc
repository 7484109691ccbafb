#include "app/gui_main.h"

#include "app/calibration_wizard.h"
#include "app/language.h"
#include "app/main_window.h"
#include "app/project_options.h"
#include "app/proofreading_stage.h"
#include "app/run_actions.h"
#include "app/version.h"
#include "widgets/document.h"
#include "widgets/file_read_task.h"
#include "widgets/review_actions.h"
#include "widgets/vtk_view_widget.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace swarmtrack {
namespace {

bool HasDisplay() {
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (platform && *platform) return true;  // the user chose a platform
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (display && *display) || (wayland && *wayland);
}

}  // namespace

int RunGui(int argc, char** argv) {
  if (!HasDisplay()) {
    std::cerr << "swarmtrack: no display is available (DISPLAY and WAYLAND_DISPLAY are unset),\n"
                 "so the window cannot open. Run it under a desktop session or xvfb-run,\n"
                 "or use the command line: swarmtrack --help\n";
    return 1;
  }
  VtkViewWidget::SetUpDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrack");
  QApplication::setApplicationName("SwarmTrack");
  QApplication::setApplicationVersion(kSwarmTrackVersion);
  QApplication::setDesktopFileName("swarmtrack");

  QCommandLineParser parser;
  parser.setApplicationDescription("SwarmTrack: 3D trajectories of swarms from stereo video.");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption exit_after("exit-after", "Close the window after <ms> milliseconds.", "ms");
  QCommandLineOption screenshot("screenshot", "Save the window to <file> once shown, then quit.",
                                "file");
  QCommandLineOption open_demo("open-demo",
                               "Open the built-in demo (generated on first use) at start.");
  QCommandLineOption frame("frame", "Show frame <n> once data is open.", "n");
  QCommandLineOption speed_colors("color-by-speed", "Colour the 3D tracks by speed.");
  QCommandLineOption hover_track(
      "hover-track", "Show track <id> as hovered in the left view (for documentation).", "id");
  parser.addOption(exit_after);
  parser.addOption(screenshot);
  parser.addOption(open_demo);
  parser.addOption(frame);
  parser.addOption(speed_colors);
  parser.addOption(hover_track);
  QCommandLineOption statistics("statistics", "Raise the statistics dock.");
  parser.addOption(statistics);
  AddProofreadingOptions(&parser);
  QCommandLineOption tracks_file("tracks", "Open the tracks CSV <file> once data is open.", "file");
  parser.addOption(tracks_file);
  QCommandLineOption review("review", "Show the review queue and go to its first item.");
  parser.addOption(review);
  QCommandLineOption review_kind(
      "review-kind", "With --review: go to the first item of <kind>, e.g. \"close approach\".",
      "kind");
  parser.addOption(review_kind);
  QCommandLineOption evaluate("evaluate",
                              "Show the evaluation and go to the first track with an error.");
  parser.addOption(evaluate);
  QCommandLineOption reconstruct_demo(
      "reconstruct-demo",
      "Open the built-in demo and reconstruct it in the background (detection, then the joint "
      "method, default options), as ./run does; the window then shows the result.");
  parser.addOption(reconstruct_demo);
  QCommandLineOption mid_run("screenshot-mid-run",
                             "With --reconstruct-demo and --screenshot: take the screenshot once "
                             "<percent> % of the frames are reconstructed, then cancel and quit.",
                             "percent");
  parser.addOption(mid_run);
  QCommandLineOption calibration_wizard(
      "calibration-wizard",
      "Open the calibration wizard on <dir>/left and <dir>/right (as `swarmtrack simulate "
      "--board-views` writes them) with a 9x6 board of 0.08 m squares, and go through it to "
      "the report; with --screenshot, save the wizard once the report shows.",
      "dir");
  parser.addOption(calibration_wizard);
  QCommandLineOption calibration_views(
      "calibration-views",
      "With --calibration-wizard, stop at the views page (and screenshot it).");
  parser.addOption(calibration_views);
  QCommandLineOption language_option(
      "lang", "Use the interface language <name> for this run: en, de or zh_CN.", "name");
  parser.addOption(language_option);
  AddProjectOptions(&parser);
  parser.process(app);

  // Before any widget exists: widgets translate their texts as they are built.
  QString language = StoredLanguage();
  if (parser.isSet(language_option)) {
    language = parser.value(language_option);
    const QStringList available = AvailableLanguages();
    if (!available.contains(language)) {
      std::cerr << "swarmtrack: --lang expects one of " << available.join(", ").toStdString()
                << ", got '" << language.toStdString() << "'\n";
      return 2;
    }
  }
  InstallTranslators(language);

  MainWindow window;
  if (parser.isSet(screenshot)) window.resize(1600, 1000);
  window.show();
  if (!ApplyProofreadingOptions(parser, &window)) return 2;
  if (!ApplyProjectOptions(parser, &window)) return 2;

  if (parser.isSet(speed_colors)) {
    if (QAction* action = window.findChild<QAction*>("ColorBySpeedAction"))
      action->setChecked(true);
  }
  if (parser.isSet(statistics)) {
    // The statistics alone in the right dock area, wide enough to read.
    if (QDockWidget* table = window.findChild<QDockWidget*>("TrackTableDock")) table->hide();
    window.statisticsDock()->show();
    window.statisticsDock()->raise();
    window.resizeDocks({window.statisticsDock()}, {620}, Qt::Horizontal);
  }
  const int start_frame = parser.value(frame).toInt();
  auto take_screenshot = [&window, &parser, &screenshot] {
    if (!parser.isSet(screenshot)) return;
    const QString path = parser.value(screenshot);
    // Give the GL view a few frames to render before grabbing.
    QTimer::singleShot(1500, &window, [&window, path] {
      if (!window.grab().save(path)) {
        std::cerr << "swarmtrack: cannot write the screenshot " << path.toStdString() << "\n";
        QApplication::exit(1);
        return;
      }
      window.close();
    });
  };
  // The demo's reconstruction; the screenshot waits for its end, or is taken mid-run.
  auto reconstruct = [&window, &parser, &screenshot, &mid_run, take_screenshot] {
    RunActions* runs = window.runActions();
    if (parser.isSet(screenshot) && parser.isSet(mid_run)) {
      const qint64 percent = parser.value(mid_run).toLongLong();
      const QString path = parser.value(screenshot);
      auto taken = std::make_shared<bool>(false);
      QObject::connect(
          runs, &RunActions::progress, &window,
          [&window, runs, percent, path, taken](const QString& stage, qint64 done, qint64 total) {
            if (*taken || stage != "reconstruct" || total <= 0 || 100 * done < percent * total)
              return;
            *taken = true;
            if (!window.grab().save(path)) {
              std::cerr << "swarmtrack: cannot write the screenshot " << path.toStdString() << "\n";
            }
            runs->cancel();
            window.close();
          });
    } else {
      QObject::connect(runs, &RunActions::runFinished, &window,
                       [take_screenshot] { take_screenshot(); });
    }
    if (!runs->reconstructWithDefaults()) take_screenshot();
  };
  if (parser.isSet(calibration_wizard)) {
    const QDir folder(parser.value(calibration_wizard));
    CalibrationWizard* wizard = window.showCalibrationWizard();
    wizard->setSources(folder.filePath("left"), folder.filePath("right"));
    BoardSpec board;
    board.square_size = 0.08;
    wizard->setBoard(board);
    const bool views_only = parser.isSet(calibration_views);
    if (parser.isSet(screenshot)) {
      const QString path = parser.value(screenshot);
      const auto grab = [wizard, path] {
        QTimer::singleShot(500, wizard, [wizard, path] {
          if (!wizard->grab().save(path)) {
            std::cerr << "swarmtrack: cannot write the screenshot " << path.toStdString() << "\n";
          }
          QApplication::exit(0);
        });
      };
      if (views_only) {
        QObject::connect(wizard, &CalibrationWizard::searchFinished, wizard, grab);
      } else {
        QObject::connect(wizard, &CalibrationWizard::calibrationFinished, wizard, grab);
      }
    }
    wizard->setAutoAdvance(
        true, views_only ? CalibrationWizard::kViewsPage : CalibrationWizard::kReportPage);
  } else if (parser.isSet(open_demo) || parser.isSet(reconstruct_demo)) {
    QObject::connect(&window, &MainWindow::demoOpened, &window,
                     [&window, &parser, &hover_track, &reconstruct_demo, reconstruct, &tracks_file,
                      &review, &review_kind, &evaluate, take_screenshot, start_frame](bool ok) {
                       if (ok) window.document()->setCurrentFrame(start_frame);
                       if (ok && parser.isSet(tracks_file)) {
                         window.openTracks(parser.value(tracks_file));
                       }
                       if (ok && parser.isSet(hover_track)) {
                         Document* document = window.document();
                         const Track* track =
                             document->tracks().Find(parser.value(hover_track).toLongLong());
                         const TrackPoint* point = track ? track->At(start_frame) : nullptr;
                         if (point && point->HasLeft()) {
                           HoverTarget hover;
                           hover.kind = HoverTarget::Kind::kTrack;
                           hover.view = View::kLeft;
                           hover.track = track->id;
                           hover.pixel = QPointF(point->left.x(), point->left.y());
                           document->setSelection({track->id});
                           document->setHover(hover);
                         }
                       }
                       if (ok && parser.isSet(reconstruct_demo)) {
                         reconstruct();
                       } else if (ok && parser.isSet(review)) {
                         window.reviewActions()->reviewFirstItem(640, parser.value(review_kind),
                                                                 take_screenshot);
                       } else if (ok && parser.isSet(evaluate)) {
                         window.reviewActions()->evaluateFirstError(640, take_screenshot);
                       } else {
                         take_screenshot();
                       }
                     });
    QTimer::singleShot(0, &window, &MainWindow::openDemo);
  } else {
    take_screenshot();
  }
  if (parser.isSet(exit_after)) {
    bool ok = false;
    const int ms = parser.value(exit_after).toInt(&ok);
    if (!ok || ms < 0) {
      std::cerr << "swarmtrack: --exit-after expects milliseconds, got '"
                << parser.value(exit_after).toStdString() << "'\n";
      return 2;
    }
    QTimer::singleShot(ms, &window, &QWidget::close);
  }
  const int status = app.exec();
  // A file read cancelled while blocked (a stalled share) may still be running:
  // end without the static destructors it might still use, so the app quits.
  if (FileReadTask::AnyReadStillRunning()) {
    std::fflush(nullptr);
    std::_Exit(status);
  }
  return status;
}

}  // namespace swarmtrack
