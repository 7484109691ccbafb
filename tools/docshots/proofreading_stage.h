#pragma once

class QCommandLineParser;

namespace swarmtrack {

class MainWindow;

// Command-line options that stage the proofreading screenshots of
// docs/user-guide.md on the built-in demo (with --open-demo):
//   --stage swap-before  an identity switch between the two tracks that come
//                        closest in the left view, made as an undoable edit,
//                        both tracks selected and framed a few frames later;
//   --stage swap-after   the same, then fixed with Tracks > Swap Identities;
//   --stage add-point    one track loses its point at the frame, then Add
//                        Point's left click is made on its detection, so
//                        the right view shows the epipolar curve to click on.
void AddProofreadingOptions(QCommandLineParser* parser);
// Returns false (after a message on stderr) for an unknown --stage value.
bool ApplyProofreadingOptions(const QCommandLineParser& parser, MainWindow* window);

}  // namespace swarmtrack
