#include "widgets/frame_prefetcher.h"

#include "core/io/error.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace swarmtrack {
namespace {

// A slow source that counts its reads and can fail on one frame.
class SlowSource : public FrameSource {
 public:
  SlowSource() : FrameSource("slow") {}
  int FrameCount() const override { return 10; }
  cv::Size FrameSize() const override { return {4, 4}; }
  double Fps() const override { return 0; }
  int Depth() const override { return CV_8U; }
  bool SupportsConcurrentReads() const override { return true; }
  cv::Mat Frame(int index) override {
    ++started;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (index == failing_frame) throw Error(ErrorCode::kParse, "corrupt frame", {"slow", 0, ""});
    last_finished = index;
    return cv::Mat(4, 4, CV_8U, cv::Scalar(index));
  }

  std::atomic<int> started{0};
  std::atomic<int> last_finished{-1};
  int failing_frame = -1;
};

TEST(FramePrefetcher, ReadsInTheBackgroundAndWaitingEndsWhenTheReadIsDone) {
  auto source = std::make_shared<SlowSource>();
  FramePrefetcher prefetcher;
  const auto start = std::chrono::steady_clock::now();
  prefetcher.Prefetch(0, source, 3);
  // Prefetch returns at once; the read runs meanwhile.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(80));
  EXPECT_EQ(prefetcher.pendingFrame(0), 3);
  prefetcher.WaitFor(0, source.get(), 3);
  EXPECT_EQ(source->last_finished, 3);
  EXPECT_EQ(source->started, 1);
}

TEST(FramePrefetcher, OneReadPerViewAtATimeAndNothingOutOfRange) {
  auto source = std::make_shared<SlowSource>();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 3);
  prefetcher.Prefetch(0, source, 4);  // view 0 is busy: skipped
  prefetcher.Prefetch(1, source, 5);  // the other view reads in parallel
  EXPECT_EQ(prefetcher.pendingFrame(0), 3);
  EXPECT_EQ(prefetcher.pendingFrame(1), 5);
  prefetcher.WaitForAll();
  EXPECT_EQ(source->started, 2);
  prefetcher.Prefetch(0, source, 10);
  prefetcher.Prefetch(0, source, -1);
  prefetcher.WaitForAll();
  EXPECT_EQ(source->started, 2);
  EXPECT_EQ(prefetcher.pendingFrame(0), 3);
}

TEST(FramePrefetcher, WaitingForAnotherFrameOrSourceDoesNotBlock) {
  auto source = std::make_shared<SlowSource>();
  auto other = std::make_shared<SlowSource>();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 3);
  prefetcher.WaitFor(0, source.get(), 4);
  prefetcher.WaitFor(0, other.get(), 3);
  prefetcher.WaitFor(1, source.get(), 3);
  EXPECT_EQ(source->last_finished, -1);  // still reading
  prefetcher.WaitForAll();
  EXPECT_EQ(source->last_finished, 3);
}

TEST(FramePrefetcher, AReadErrorStaysInTheBackground) {
  auto source = std::make_shared<SlowSource>();
  source->failing_frame = 2;
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 2);
  EXPECT_NO_THROW(prefetcher.WaitFor(0, source.get(), 2));
  EXPECT_EQ(source->last_finished, -1);
  // The reader that needs the frame gets the error itself.
  EXPECT_THROW(source->Frame(2), Error);
}

}  // namespace
}  // namespace swarmtrack
