#include "app/project_options.h"

#include "app/main_window.h"
#include "app/project_actions.h"
#include "core/tracks/tracks_csv.h"
#include "widgets/document/document.h"
#include "widgets/document/local_path.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QTimer>

#include <iostream>

namespace swarmtrack {

void AddProjectOptions(QCommandLineParser* parser) {
  parser->addOption({"project", "Open the project <file> (.swarmproj) at start.", "file"});
  parser->addOption({"import-tracks",
                     "Then import the tracks <file> (tracks CSV, DLTdv8 xyzpts or xypts) as one "
                     "undoable edit.",
                     "file"});
  parser->addOption({"autosave-interval",
                     "Autosave every <ms> milliseconds while modified (default 60000).", "ms"});
  parser->addOption({"restore-recovery",
                     "What to do with unsaved work left by a crash: ask (default), yes or no.",
                     "what", "ask"});
  parser->addOption({"dump-tracks",
                     "Once started (and restored), write the tracks CSV to <file> and quit "
                     "without asking (for tests).",
                     "file"});
}

bool ApplyProjectOptions(const QCommandLineParser& parser, MainWindow* window) {
  ProjectActions* project = window->projectActions();
  if (parser.isSet("autosave-interval")) {
    bool ok = false;
    const int ms = parser.value("autosave-interval").toInt(&ok);
    if (!ok || ms < 10) {
      std::cerr << "swarmtrack: --autosave-interval expects milliseconds >= 10, got '"
                << parser.value("autosave-interval").toStdString() << "'\n";
      return false;
    }
    project->setAutosaveInterval(ms);
  }
  const QString restore = parser.value("restore-recovery");
  ProjectActions::RecoveryChoice choice = ProjectActions::RecoveryChoice::kAsk;
  if (restore == "yes") {
    choice = ProjectActions::RecoveryChoice::kRestore;
  } else if (restore == "no") {
    choice = ProjectActions::RecoveryChoice::kDiscard;
  } else if (restore != "ask") {
    std::cerr << "swarmtrack: --restore-recovery expects ask, yes or no, got '"
              << restore.toStdString() << "'\n";
    return false;
  }
  if (parser.isSet("exit-after") || parser.isSet("dump-tracks")) {
    project->setPromptOnClose(false);
  }
  const QString project_file = parser.value("project");
  const QString import_file = parser.value("import-tracks");
  const QString dump_file = parser.value("dump-tracks");
  // Once the event loop runs, so the dialogs can show.
  QTimer::singleShot(0, window, [=] {
    const bool restored = project->offerRecovery(choice);
    if (!restored && !project_file.isEmpty()) project->openProjectFile(project_file);
    if (!import_file.isEmpty()) {
      if (const auto format = ProjectActions::DetectTracksFormat(import_file)) {
        project->importTracks(import_file, *format);
      } else {
        std::cerr << "swarmtrack: --import-tracks: " << import_file.toStdString()
                  << " is neither a tracks CSV nor a DLTdv8 file\n";
      }
    }
    if (!dump_file.isEmpty()) {
      try {
        WriteTracksCsv(LocalPath(dump_file), window->document()->tracks());
      } catch (const std::exception& error) {
        std::cerr << "swarmtrack: --dump-tracks: " << error.what() << "\n";
        QApplication::exit(1);
        return;
      }
      window->close();
    }
  });
  return true;
}

}  // namespace swarmtrack
