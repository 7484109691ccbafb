#include "app/cli/terminal_progress.h"

#include <atomic>
#include <iostream>
#include <unistd.h>

namespace swarmtrack::cli {
namespace {

std::atomic<const StopToken*> interrupt_token{nullptr};

void RequestStopOnSignal(int) {
  if (const StopToken* token = interrupt_token.load()) token->RequestStop();
}

}  // namespace

TerminalProgress::TerminalProgress() : enabled_(isatty(STDERR_FILENO) == 1) {}

void TerminalProgress::Report(const Progress& progress) {
  if (!enabled_) return;
  const int percent =
      progress.total > 0 ? static_cast<int>(100 * progress.done / progress.total) : 0;
  if (progress.stage == stage_ && percent == percent_ && progress.done != progress.total) return;
  stage_ = progress.stage;
  percent_ = percent;
  // "\033[K" clears what a longer previous line left behind.
  std::cerr << "\r" << progress.stage << ": " << progress.done << "/" << progress.total << " ("
            << percent << "%)";
  if (!progress.message.empty()) std::cerr << " " << progress.message;
  std::cerr << "\033[K" << std::flush;
  shown_ = true;
}

void TerminalProgress::Finish() {
  if (shown_) std::cerr << "\n";
  shown_ = false;
}

ScopedInterruptStop::ScopedInterruptStop(const StopToken& stop) : stop_(stop) {
  interrupt_token = &stop_;
  previous_handler_ = std::signal(SIGINT, RequestStopOnSignal);
}

ScopedInterruptStop::~ScopedInterruptStop() {
  std::signal(SIGINT, previous_handler_);
  interrupt_token = nullptr;
}

}  // namespace swarmtrack::cli
