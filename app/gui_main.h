#pragma once

namespace swarmtrack {

// Starts the GUI. Handles the GUI-only options: --exit-after MS (close the
// window after MS milliseconds; used by tests) and --screenshot FILE (save
// the window as a PNG once shown, then quit), --open-demo (open the built-in
// demo at start; a screenshot then waits for it), --frame N,
// --color-by-speed, --hover-track ID, --statistics, --lang NAME (the
// interface language for this run instead of the stored or system one),
// --tracks FILE (open a tracks CSV after the demo), --review [--review-kind
// KIND] (the review queue at its first item) and --evaluate (the evaluation
// at the track with errors that matches its truth longest).
int RunGui(int argc, char** argv);

}  // namespace swarmtrack
