#include "widgets/tasks/frame_prefetcher.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

#include <atomic>
#include <future>

namespace swarmtrack {
namespace {

// A source whose reads wait until the test opens the gate; counts its reads
// and can fail on one frame.
class GatedSource : public FrameSource {
 public:
  explicit GatedSource(bool concurrent = true)
      : FrameSource("gated"), concurrent_(concurrent), gate_(open_.get_future().share()) {}
  int FrameCount() const override { return 10; }
  cv::Size FrameSize() const override { return {4, 4}; }
  double Fps() const override { return 0; }
  int Depth() const override { return CV_8U; }
  bool SupportsConcurrentReads() const override { return concurrent_; }
  cv::Mat Frame(int index) override {
    ++started;
    gate_.wait();
    if (index == failing_frame) throw Error(ErrorCode::kParse, "corrupt frame", {"gated", 0, ""});
    last_finished = index;
    return cv::Mat(4, 4, CV_8U, cv::Scalar(index));
  }
  void Open() { open_.set_value(); }

  std::atomic<int> started{0};
  std::atomic<int> last_finished{-1};
  int failing_frame = -1;

 private:
  bool concurrent_;
  std::promise<void> open_;
  std::shared_future<void> gate_;
};

TEST(FramePrefetcher, ReadsInTheBackgroundAndWaitingEndsWhenTheReadIsDone) {
  auto source = std::make_shared<GatedSource>();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 3);
  // Prefetch returned while the read is still held at the gate.
  EXPECT_EQ(source->last_finished, -1);
  EXPECT_EQ(prefetcher.pendingFrame(0), 3);
  source->Open();
  prefetcher.WaitFor(0, source.get(), 3);
  EXPECT_EQ(source->last_finished, 3);
  EXPECT_EQ(source->started, 1);
}

TEST(FramePrefetcher, OneReadPerViewAtATimeAndNothingOutOfRange) {
  auto source = std::make_shared<GatedSource>();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 3);
  prefetcher.Prefetch(0, source, 4);  // view 0 is busy: skipped
  prefetcher.Prefetch(1, source, 5);  // the other view reads in parallel
  EXPECT_EQ(prefetcher.pendingFrame(0), 3);
  EXPECT_EQ(prefetcher.pendingFrame(1), 5);
  source->Open();
  prefetcher.WaitForAll();
  EXPECT_EQ(source->started, 2);
  prefetcher.Prefetch(0, source, 10);
  prefetcher.Prefetch(0, source, -1);
  prefetcher.WaitForAll();
  EXPECT_EQ(source->started, 2);
  EXPECT_EQ(prefetcher.pendingFrame(0), 3);
}

TEST(FramePrefetcher, WaitingForAnotherFrameOrSourceReturnsAtOnce) {
  auto source = std::make_shared<GatedSource>();
  auto other = std::make_shared<GatedSource>();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 3);
  // Each of these would wait forever if it waited for the gated read.
  prefetcher.WaitFor(0, source.get(), 4);
  prefetcher.WaitFor(0, other.get(), 3);
  prefetcher.WaitFor(1, source.get(), 3);
  EXPECT_EQ(source->last_finished, -1);
  source->Open();
  prefetcher.WaitForAll();
  EXPECT_EQ(source->last_finished, 3);
}

TEST(FramePrefetcher, AReadErrorStaysInTheBackground) {
  auto source = std::make_shared<GatedSource>();
  source->failing_frame = 2;
  source->Open();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, source, 2);
  EXPECT_NO_THROW(prefetcher.WaitFor(0, source.get(), 2));
  EXPECT_EQ(source->last_finished, -1);
  // The reader that needs the frame gets the error itself.
  EXPECT_THROW(source->Frame(2), Error);
}

TEST(FramePrefetcher, LeavesSequentialDecodersAloneAndLetsGoOfSourcesOnReset) {
  auto video = std::make_shared<GatedSource>(/*concurrent=*/false);
  video->Open();
  FramePrefetcher prefetcher;
  prefetcher.Prefetch(0, video, 3);
  prefetcher.WaitForAll();
  EXPECT_EQ(video->started, 0);

  auto images = std::make_shared<GatedSource>();
  images->Open();
  prefetcher.Prefetch(1, images, 4);
  prefetcher.WaitForAll();
  EXPECT_GT(images.use_count(), 1);  // the prefetcher still holds it
  prefetcher.Reset();
  EXPECT_EQ(images.use_count(), 1);
  EXPECT_EQ(prefetcher.pendingFrame(1), -1);
}

}  // namespace
}  // namespace swarmtrack
