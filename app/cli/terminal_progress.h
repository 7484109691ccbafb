#pragma once

#include "core/base/progress.h"

#include <csignal>
#include <string>

namespace swarmtrack::cli {

// "\r" progress on a terminal (stderr); nothing when stderr is a file or a pipe.
class TerminalProgress {
 public:
  TerminalProgress();
  ~TerminalProgress() { Finish(); }

  void Report(const Progress& progress);
  // Ends the progress line, if one was shown.
  void Finish();

 private:
  bool enabled_;
  bool shown_ = false;
  std::string stage_;
  int percent_ = -1;
};

// While alive, Ctrl-C asks `stop` to stop instead of ending the process, so
// a command can finish the frame in flight and say what it kept.
class ScopedInterruptStop {
 public:
  explicit ScopedInterruptStop(const StopToken& stop);
  ~ScopedInterruptStop();
  ScopedInterruptStop(const ScopedInterruptStop&) = delete;
  ScopedInterruptStop& operator=(const ScopedInterruptStop&) = delete;

 private:
  StopToken stop_;
  void (*previous_handler_)(int);
};

}  // namespace swarmtrack::cli
