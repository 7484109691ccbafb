#pragma once

#include <QCommandLineOption>

class QApplication;
class QCommandLineParser;

namespace swarmtrack {

class MainWindow;

// Starts the window (`swarmtrack` without a command). Its options:
// --exit-after MS (close the window after MS milliseconds; tests),
// --open-demo (the built-in demo, generated on first use), --reconstruct-demo
// (the demo, then detection and the joint method with default options, as
// ./run does), --lang NAME (the interface language for this run instead of
// the stored or system one) and the project options (project_options.h).
// The documentation screenshots are staged by a separate program,
// swarmtrack-docshots (tools/docshots).
int RunGui(int argc, char** argv);

// --- the start that RunGui and swarmtrack-docshots share ---------------------

// Before the QApplication: false, after saying why on stderr, when there is
// no display to open a window on; else sets up the OpenGL surface format.
bool PrepareGui(const char* program);
// After it: the names QSettings and the desktop use.
void NameApplication();

// The window's own options, defined once.
struct GuiOptions {
  QCommandLineOption exit_after;
  QCommandLineOption open_demo;
  QCommandLineOption reconstruct_demo;
  QCommandLineOption language;

  GuiOptions();
  void addTo(QCommandLineParser* parser) const;
  // Before any widget exists (widgets translate their texts as they are
  // built): installs the --lang or stored language; false (after a message)
  // for an unknown one.
  bool installLanguage(const QCommandLineParser& parser) const;
  // On a shown window: opens the demo (and reconstructs it) when asked, and
  // schedules --exit-after; false (after a message) for a bad value.
  bool apply(const QCommandLineParser& parser, MainWindow* window) const;
};

// app.exec(), then a quit that does not wait for a file read still blocked
// on a stalled share (FileReadTask::AnyReadStillRunning).
int ExecGui(QApplication& app);

}  // namespace swarmtrack
