#include "core/base/progress.h"

namespace swarmtrack {

const char* RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kSuccess: return "success";
    case RunStatus::kCancelled: return "cancelled";
    case RunStatus::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace swarmtrack
