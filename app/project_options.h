#pragma once

class QCommandLineParser;

namespace swarmtrack {

class MainWindow;

// The GUI options of projects, autosave and recovery:
//   --project FILE              open a .swarmproj at start
//   --import-tracks FILE        then import tracks (CSV, DLTdv8 xyzpts/xypts) as one undoable edit
//   --autosave-interval MS      autosave period (default 60000), for tests
//   --restore-recovery WHAT     ask (default), yes or no: what to do with recovery files
//   --dump-tracks FILE          once started, write the tracks CSV to FILE and quit
//                               without asking (tests)
// Scripted runs (--exit-after, --dump-tracks; swarmtrack-docshots) close
// without the unsaved-changes prompt.
void AddProjectOptions(QCommandLineParser* parser);

// Applies them to a shown window; false (after a message on stderr) for a bad value.
bool ApplyProjectOptions(const QCommandLineParser& parser, MainWindow* window);

}  // namespace swarmtrack
