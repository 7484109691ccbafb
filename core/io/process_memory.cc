#include "core/io/process_memory.h"

#include <fstream>
#include <string>

#include <malloc.h>
#include <sys/resource.h>

namespace swarmtrack {
namespace {

// A value of /proc/self/status in MiB ("VmHWM", "VmRSS"); negative when unreadable.
double ProcStatusMiB(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key + ":", 0) == 0) {
      try {
        return std::stod(line.substr(key.size() + 1)) / 1024.0;
      } catch (const std::exception&) {
        return -1.0;
      }
    }
  }
  return -1.0;
}

}  // namespace

double PeakResidentMiB() {
  const double peak = ProcStatusMiB("VmHWM");
  if (peak >= 0.0) return peak;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

double ResidentMiB() {
  const double resident = ProcStatusMiB("VmRSS");
  return resident >= 0.0 ? resident : 0.0;
}

double RestartPeakResidentMiB() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
  return ResidentMiB();
}

}  // namespace swarmtrack
