#include "core/io/process_memory.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace swarmtrack {
namespace {

TEST(ProcessMemory, PeakFollowsAnAllocationAndRestarts) {
  const double before = RestartPeakResidentMiB();
  EXPECT_GT(before, 0.0);
  {
    constexpr size_t kBytes = 64u << 20;
    std::unique_ptr<char[]> block(new char[kBytes]);
    std::memset(block.get(), 1, kBytes);  // touched, so resident
    EXPECT_GE(PeakResidentMiB(), before + 60.0);
    EXPECT_GE(ResidentMiB(), before + 60.0);
  }
  // The block is freed: the peak stays until restarted.
  EXPECT_GE(PeakResidentMiB(), before + 60.0);
#if !defined(__SANITIZE_ADDRESS__)
  // (AddressSanitizer keeps freed memory in quarantine: it stays resident.)
  EXPECT_LT(RestartPeakResidentMiB(), before + 30.0);
  EXPECT_LT(PeakResidentMiB(), before + 30.0);
#endif
}

}  // namespace
}  // namespace swarmtrack
