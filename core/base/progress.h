#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace swarmtrack {

// How a controller's Run() ended.
enum class RunStatus { kSuccess, kCancelled, kFailed };

const char* RunStatusName(RunStatus status);

// A progress report. Controllers may add their own richer report type.
struct Progress {
  std::string stage;    // e.g. "background", "detect", "reconstruct"
  int64_t done = 0;     // units of work finished in this stage
  int64_t total = 0;    // units in this stage, 0 if unknown
  std::string message;  // optional human-readable detail
};

using ProgressCallback = std::function<void(const Progress&)>;

// Shared, copyable stop flag. A GUI's Cancel calls RequestStop(); the
// controller polls StopRequested() at least once per frame.
class StopToken {
 public:
  StopToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void RequestStop() const { flag_->store(true, std::memory_order_relaxed); }
  bool StopRequested() const { return flag_->load(std::memory_order_relaxed); }
  void Reset() const { flag_->store(false, std::memory_order_relaxed); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

}  // namespace swarmtrack
