#include "widgets/tasks/frame_prefetcher.h"

#include <chrono>

namespace swarmtrack {

FramePrefetcher::~FramePrefetcher() { WaitForAll(); }

void FramePrefetcher::Prefetch(int view_index, std::shared_ptr<FrameSource> source,
                               FrameIndex frame) {
  Read& read = reads_.at(view_index);
  if (read.done.valid() &&
      read.done.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return;
  }
  if (!source || !source->SupportsConcurrentReads() || frame < 0 || frame >= source->FrameCount()) {
    return;
  }
  read.source = source;
  read.frame = frame;
  read.done = std::async(std::launch::async, [source = std::move(source), frame] {
    try {
      source->Frame(frame);  // lands in the source's cache
    } catch (const std::exception&) {
      // The reader that needs this frame reads it again and reports the error.
    }
  });
}

void FramePrefetcher::WaitFor(int view_index, const FrameSource* source, FrameIndex frame) {
  Read& read = reads_.at(view_index);
  if (read.done.valid() && read.source.get() == source && read.frame == frame) read.done.wait();
}

void FramePrefetcher::WaitForAll() {
  for (Read& read : reads_) {
    if (read.done.valid()) read.done.wait();
  }
}

void FramePrefetcher::Reset() {
  WaitForAll();
  reads_ = {};
}

}  // namespace swarmtrack
