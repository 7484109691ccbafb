#pragma once

#include "core/io/video_source.h"
#include "core/tracks/track_set.h"

#include <array>
#include <future>
#include <memory>

namespace swarmtrack {

// Reads the frame after the current one in the background, so that frame
// stepping and playback find it decoded in the source's cache instead of
// decoding it while the user waits. One read per view at a time.
class FramePrefetcher {
 public:
  static constexpr int kViews = 2;

  FramePrefetcher() = default;
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;
  ~FramePrefetcher();  // waits for the reads in flight

  // Starts reading `frame` of `source` for view `view_index`, unless a read
  // for that view is still in flight or the source does not support
  // concurrent reads (a video decoder: the read would delay the one the view
  // needs). Read errors are left to the reader that needs the frame, which
  // gets the same error with its context.
  void Prefetch(int view_index, std::shared_ptr<FrameSource> source, FrameIndex frame);
  // Waits for a read of this frame of this source in flight for the view:
  // waiting is never slower than reading the frame a second time.
  void WaitFor(int view_index, const FrameSource* source, FrameIndex frame);
  // Frame of the view's last read started, or -1.
  FrameIndex pendingFrame(int view_index) const { return reads_.at(view_index).frame; }
  // Waits for every read in flight.
  void WaitForAll();
  // Waits for the reads in flight and lets go of their sources.
  void Reset();

 private:
  struct Read {
    std::shared_ptr<FrameSource> source;
    FrameIndex frame = -1;
    std::future<void> done;
  };
  std::array<Read, kViews> reads_;
};

}  // namespace swarmtrack
