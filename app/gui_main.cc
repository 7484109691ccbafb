#include "app/gui_main.h"

#include "app/language.h"
#include "app/main_window.h"
#include "app/project_options.h"
#include "app/run_actions.h"
#include "app/version.h"
#include "widgets/scene/vtk_view_widget.h"
#include "widgets/tasks/file_read_task.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <iostream>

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

bool PrepareGui(const char* program) {
  if (!HasDisplay()) {
    std::cerr << program
              << ": no display is available (DISPLAY and WAYLAND_DISPLAY are unset),\n"
                 "so the window cannot open. Run it under a desktop session or xvfb-run,\n"
                 "or use the command line: swarmtrack --help\n";
    return false;
  }
  VtkViewWidget::SetUpDefaultSurfaceFormat();
  return true;
}

void NameApplication() {
  QApplication::setOrganizationName("SwarmTrack");
  QApplication::setApplicationName("SwarmTrack");
  QApplication::setApplicationVersion(kSwarmTrackVersion);
  QApplication::setDesktopFileName("swarmtrack");
}

GuiOptions::GuiOptions()
    : exit_after("exit-after", "Close the window after <ms> milliseconds.", "ms"),
      open_demo("open-demo", "Open the built-in demo (generated on first use) at start."),
      reconstruct_demo(
          "reconstruct-demo",
          "Open the built-in demo and reconstruct it in the background (detection, then the "
          "joint method, default options), as ./run does; the window then shows the result."),
      language("lang", "Use the interface language <name> for this run: en, de or zh_CN.", "name") {
}

void GuiOptions::addTo(QCommandLineParser* parser) const {
  parser->addOption(exit_after);
  parser->addOption(open_demo);
  parser->addOption(reconstruct_demo);
  parser->addOption(language);
}

bool GuiOptions::installLanguage(const QCommandLineParser& parser) const {
  QString name = StoredLanguage();
  if (parser.isSet(language)) {
    name = parser.value(language);
    const QStringList available = AvailableLanguages();
    if (!available.contains(name)) {
      std::cerr << "swarmtrack: --lang expects one of " << available.join(", ").toStdString()
                << ", got '" << name.toStdString() << "'\n";
      return false;
    }
  }
  InstallTranslators(name);
  return true;
}

bool GuiOptions::apply(const QCommandLineParser& parser, MainWindow* window) const {
  int exit_ms = -1;
  if (parser.isSet(exit_after)) {
    bool ok = false;
    exit_ms = parser.value(exit_after).toInt(&ok);
    if (!ok || exit_ms < 0) {
      std::cerr << "swarmtrack: --exit-after expects milliseconds, got '"
                << parser.value(exit_after).toStdString() << "'\n";
      return false;
    }
  }
  if (parser.isSet(reconstruct_demo)) {
    QObject::connect(window, &MainWindow::demoOpened, window, [window](bool ok) {
      if (ok) window->runActions()->reconstructWithDefaults();
    });
  }
  if (parser.isSet(open_demo) || parser.isSet(reconstruct_demo)) {
    QTimer::singleShot(0, window, &MainWindow::openDemo);
  }
  if (exit_ms >= 0) QTimer::singleShot(exit_ms, window, &QWidget::close);
  return true;
}

int ExecGui(QApplication& app) {
  const int status = app.exec();
  // A file read cancelled while blocked (a stalled share) may still be running:
  // end without the static destructors it might still use, so the app quits.
  if (FileReadTask::AnyReadStillRunning()) {
    std::fflush(nullptr);
    std::_Exit(status);
  }
  return status;
}

int RunGui(int argc, char** argv) {
  if (!PrepareGui("swarmtrack")) return 1;
  QApplication app(argc, argv);
  NameApplication();

  QCommandLineParser parser;
  parser.setApplicationDescription("SwarmTrack: 3D trajectories of swarms from stereo video.");
  parser.addHelpOption();
  parser.addVersionOption();
  const GuiOptions options;
  options.addTo(&parser);
  AddProjectOptions(&parser);
  parser.process(app);
  if (!options.installLanguage(parser)) return 2;

  MainWindow window;
  window.show();
  if (!ApplyProjectOptions(parser, &window)) return 2;
  if (!options.apply(parser, &window)) return 2;
  return ExecGui(app);
}

}  // namespace swarmtrack
