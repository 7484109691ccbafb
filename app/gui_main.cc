#include "app/gui_main.h"

#include <cstdlib>
#include <iostream>

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include "app/main_window.h"
#include "app/version.h"
#include "widgets/vtk_view_widget.h"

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

  QCommandLineParser parser;
  parser.setApplicationDescription("SwarmTrack: 3D trajectories of swarms from stereo video.");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption exit_after("exit-after", "Close the window after <ms> milliseconds.", "ms");
  QCommandLineOption screenshot("screenshot", "Save the window to <file> once shown, then quit.",
                                "file");
  parser.addOption(exit_after);
  parser.addOption(screenshot);
  parser.process(app);

  MainWindow window;
  window.show();

  if (parser.isSet(screenshot)) {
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
  return app.exec();
}

}  // namespace swarmtrack
