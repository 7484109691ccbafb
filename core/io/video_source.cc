#include "core/io/video_source.h"

#include "core/base/error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <list>
#include <mutex>
#include <system_error>
#include <utility>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

std::string LowerExtension(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool IsImageFilePath(const std::string& path) {
  const std::string extension = LowerExtension(path);
  return extension == ".png" || extension == ".tif" || extension == ".tiff" ||
         extension == ".jpg" || extension == ".jpeg";
}

std::string SizeText(const cv::Size& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

std::string DepthText(int depth) {
  switch (depth) {
    case CV_8U:
      return "8-bit";
    case CV_16U:
      return "16-bit";
    default:
      return "unsupported depth " + std::to_string(depth);
  }
}

// Converts a decoded image to one channel; returns an empty Mat for depths
// other than 8U and 16U.
cv::Mat ToGray(const cv::Mat& image) {
  if (image.depth() != CV_8U && image.depth() != CV_16U) return {};
  switch (image.channels()) {
    case 1:
      return image;
    case 3: {
      cv::Mat gray;
      cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
      return gray;
    }
    case 4: {
      cv::Mat gray;
      cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
      return gray;
    }
    default:
      return {};
  }
}

void ThrowOnInvalidOptions(const FrameSourceOptions& options, const std::string& path) {
  const auto problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front(), {path, 0, ""});
}

// Shared by the file-backed sources: the frame offset, range checks, the LRU
// cache and the size/depth consistency check. Subclasses only decode.
class CachedFrameSource : public FrameSource {
 public:
  CachedFrameSource(std::string path, const FrameSourceOptions& options)
      : FrameSource(std::move(path)), options_(options) {}

  int FrameCount() const override { return raw_frame_count_ - options_.frame_offset; }
  cv::Size FrameSize() const override { return size_; }
  int Depth() const override { return depth_; }

  cv::Mat Frame(int index) override {
    if (index < 0 || index >= FrameCount()) {
      throw Error(ErrorCode::kInvalidArgument,
                  "frame " + std::to_string(index) + " is out of range: the source has " +
                      std::to_string(FrameCount()) + " frames",
                  {path(), 0, ""});
    }
    const int raw_index = index + options_.frame_offset;
    {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      for (auto it = cache_.begin(); it != cache_.end(); ++it) {
        if (it->first == raw_index) {
          cache_.splice(cache_.begin(), cache_, it);
          return cache_.front().second;
        }
      }
    }
    cv::Mat frame;
    if (SupportsConcurrentReads()) {
      frame = CheckedDecode(index, raw_index);
    } else {
      std::lock_guard<std::mutex> lock(decode_mutex_);
      frame = CheckedDecode(index, raw_index);
    }
    if (options_.cache_frames > 0) {
      std::lock_guard<std::mutex> lock(cache_mutex_);
      // Another thread may have decoded the same frame meanwhile.
      for (const auto& entry : cache_) {
        if (entry.first == raw_index) return frame;
      }
      cache_.emplace_front(raw_index, frame);
      if (static_cast<int>(cache_.size()) > options_.cache_frames) cache_.pop_back();
    }
    return frame;
  }

 protected:
  // Decodes the file's frame raw_index; returns an empty Mat when the data
  // cannot be decoded. May throw Error with a more specific message.
  virtual cv::Mat Decode(int raw_index) = 0;
  // Why the last Decode() returned nothing, for the message.
  virtual std::string FailureReason() const { return "the data is missing or corrupt"; }
  // Names the frame in messages, e.g. "frame 4 (image '000004.png')".
  virtual std::string DescribeFrame(int index, int raw_index) const {
    std::string text = "frame " + std::to_string(index);
    if (raw_index != index) text += " (file frame " + std::to_string(raw_index) + ")";
    return text;
  }

  // Decodes raw frame 0 (or the first frame after the offset) to fix size
  // and depth; called by the subclass once it knows raw_frame_count.
  void Initialize(int raw_frame_count) {
    raw_frame_count_ = raw_frame_count;
    if (options_.frame_offset >= raw_frame_count_) {
      throw Error(ErrorCode::kInvalidArgument,
                  "frame offset " + std::to_string(options_.frame_offset) +
                      " leaves no frames: the source has " + std::to_string(raw_frame_count_),
                  {path(), 0, ""});
    }
    cv::Mat first = ToGray(DecodeOrThrow(0, options_.frame_offset));
    if (first.empty()) {
      throw Error(ErrorCode::kValidation,
                  DescribeFrame(0, options_.frame_offset) +
                      " has an unsupported pixel format: expected 8- or 16-bit gray or colour",
                  {path(), 0, ""});
    }
    size_ = first.size();
    depth_ = first.depth();
    if (options_.cache_frames > 0) cache_.emplace_front(options_.frame_offset, first);
  }

 private:
  cv::Mat DecodeOrThrow(int index, int raw_index) {
    cv::Mat decoded;
    try {
      decoded = Decode(raw_index);
    } catch (const cv::Exception& error) {
      throw Error(ErrorCode::kParse,
                  "cannot decode " + DescribeFrame(index, raw_index) + ": " + error.what(),
                  {path(), 0, ""});
    }
    if (decoded.empty()) {
      throw Error(ErrorCode::kParse,
                  "cannot decode " + DescribeFrame(index, raw_index) + ": " + FailureReason(),
                  {path(), 0, ""});
    }
    return decoded;
  }

  cv::Mat CheckedDecode(int index, int raw_index) {
    const cv::Mat decoded = DecodeOrThrow(index, raw_index);
    cv::Mat gray = ToGray(decoded);
    if (gray.empty() || gray.depth() != depth_) {
      throw Error(ErrorCode::kValidation,
                  DescribeFrame(index, raw_index) + " is " + DepthText(decoded.depth()) + " with " +
                      std::to_string(decoded.channels()) + " channels; expected " +
                      DepthText(depth_) + " like the first frame",
                  {path(), 0, ""});
    }
    if (gray.size() != size_) {
      throw Error(ErrorCode::kValidation,
                  DescribeFrame(index, raw_index) + " is " + SizeText(gray.size()) +
                      " pixels; expected " + SizeText(size_) + " like the first frame",
                  {path(), 0, ""});
    }
    return gray;
  }

  FrameSourceOptions options_;
  int raw_frame_count_ = 0;
  cv::Size size_;
  int depth_ = CV_8U;
  std::mutex cache_mutex_;
  std::list<std::pair<int, cv::Mat>> cache_;  // most recently used first
  std::mutex decode_mutex_;                   // for decoders with state
};

class VideoFileSource : public CachedFrameSource {
 public:
  VideoFileSource(const std::string& path, const FrameSourceOptions& options)
      : CachedFrameSource(path, options) {
    if (!Open()) {
      throw Error(ErrorCode::kParse, "cannot open the video: no decoder accepts this file",
                  {path, 0, ""});
    }
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!std::isfinite(fps_) || fps_ < 0) fps_ = 0;
    double reported = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    int frame_count = 0;
    if (std::isfinite(reported) && reported >= 1 && reported < 1e9) {
      frame_count = static_cast<int>(std::lround(reported));
    } else {
      // Some containers do not store their length: count by grabbing.
      while (capture_.grab()) ++frame_count;
      capture_.release();
      if (!Open()) throw Error(ErrorCode::kIo, "cannot reopen the video", {path, 0, ""});
    }
    if (frame_count == 0) {
      throw Error(ErrorCode::kValidation, "the video holds no frames", {path, 0, ""});
    }
    header_frames_ = frame_count;
    readable_end_ = frame_count;
    Initialize(frame_count);
  }

  double Fps() const override { return fps_; }

 protected:
  std::string FailureReason() const override {
    if (readable_end_ >= header_frames_) return "the data is missing or corrupt";
    return "the video ends after file frame " + std::to_string(readable_end_ - 1) +
           " although its header says " + std::to_string(header_frames_) + " frames";
  }

  cv::Mat Decode(int raw_index) override {
    // Past the end of the data the file really holds: fail at once instead of
    // decoding the whole readable part again for every lost frame.
    if (raw_index >= readable_end_) return {};
    // Short forward jumps decode through (exact and cheap); other jumps seek.
    // Once a read has failed (e.g. a truncated file without an index), seeking
    // cannot be trusted to land on the right frame: reopen and decode from 0.
    const bool decode_through =
        next_position_ >= 0 && raw_index >= next_position_ &&
        (seek_unreliable_ || raw_index - next_position_ <= kMaxDecodeThrough);
    if (!decode_through) {
      if (seek_unreliable_) {
        capture_.release();
        if (!Open()) return Fail();
        next_position_ = 0;
        position_exact_ = true;
      } else {
        capture_.set(cv::CAP_PROP_POS_FRAMES, raw_index);
        next_position_ = raw_index;
        position_exact_ = false;
      }
    }
    for (; next_position_ < raw_index; ++next_position_) {
      if (!capture_.grab()) return Fail();
    }
    cv::Mat frame;
    if (!capture_.read(frame)) return Fail();
    next_position_ = raw_index + 1;
    return frame;
  }

 private:
  bool Open() {
    try {
      // FFmpeg seeks frame-accurately; other backends only when it is missing.
      if (cv::videoio_registry::hasBackend(cv::CAP_FFMPEG)) {
        return capture_.open(path(), cv::CAP_FFMPEG);
      }
      return capture_.open(path(), cv::CAP_ANY);
    } catch (const cv::Exception&) {
      return false;
    }
  }

  cv::Mat Fail() {
    // Reached by decoding from the start: the data ends here.
    if (position_exact_ && next_position_ >= 0) {
      readable_end_ = std::min(readable_end_, next_position_);
    }
    next_position_ = -1;  // unknown
    seek_unreliable_ = true;
    return {};
  }

  // Longest forward jump decoded frame by frame instead of seeking.
  static constexpr int kMaxDecodeThrough = 32;

  cv::VideoCapture capture_;
  double fps_ = 0;
  int next_position_ = 0;       // file frame the next read() returns, -1 if unknown
  bool position_exact_ = true;  // next_position_ was reached without seeking
  bool seek_unreliable_ = false;
  int header_frames_ = 0;  // frame count the container reports
  int readable_end_ = 0;   // first file frame known to be lost (truncated data)
};

class ImageSequenceSource : public CachedFrameSource {
 public:
  ImageSequenceSource(const std::string& folder, const FrameSourceOptions& options)
      : CachedFrameSource(folder, options) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder, error)) {
      if (entry.is_regular_file(error) && IsImageFilePath(entry.path().string())) {
        files_.push_back(entry.path().filename().string());
      }
    }
    if (error) {
      throw Error(ErrorCode::kIo, "cannot list the folder: " + error.message(), {folder, 0, ""});
    }
    if (files_.empty()) {
      throw Error(ErrorCode::kValidation, "the folder holds no PNG, TIFF or JPEG images",
                  {folder, 0, ""});
    }
    std::sort(files_.begin(), files_.end(), NaturalLess);
    Initialize(static_cast<int>(files_.size()));
  }

  double Fps() const override { return 0; }
  // Each image is decoded on its own: frames may be read from many threads.
  bool SupportsConcurrentReads() const override { return true; }

 protected:
  cv::Mat Decode(int raw_index) override {
    const std::string file = (fs::path(path()) / files_[raw_index]).string();
    return cv::imread(file, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  }

  std::string DescribeFrame(int index, int raw_index) const override {
    return "frame " + std::to_string(index) + " (image '" + files_[raw_index] + "')";
  }

 private:
  std::vector<std::string> files_;  // names inside the folder, natural order
};

}  // namespace

std::vector<std::string> FrameSourceOptions::Validate() const {
  std::vector<std::string> problems;
  if (frame_offset < 0) {
    problems.push_back("frame offset must be >= 0, got " + std::to_string(frame_offset));
  }
  if (cache_frames < 0) {
    problems.push_back("cache size must be >= 0 frames, got " + std::to_string(cache_frames));
  }
  return problems;
}

bool IsVideoFilePath(const std::string& path) {
  const std::string extension = LowerExtension(path);
  return extension == ".avi" || extension == ".mp4" || extension == ".mkv" || extension == ".mov";
}

std::unique_ptr<FrameSource> OpenVideoFile(const std::string& path,
                                           const FrameSourceOptions& options) {
  ThrowOnInvalidOptions(options, path);
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw Error(ErrorCode::kFileNotFound, "no such video file", {path, 0, ""});
  }
  return std::make_unique<VideoFileSource>(path, options);
}

std::unique_ptr<FrameSource> OpenImageSequence(const std::string& folder,
                                               const FrameSourceOptions& options) {
  ThrowOnInvalidOptions(options, folder);
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    throw Error(ErrorCode::kFileNotFound, "no such image folder", {folder, 0, ""});
  }
  return std::make_unique<ImageSequenceSource>(folder, options);
}

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& path,
                                             const FrameSourceOptions& options) {
  std::error_code error;
  if (fs::is_directory(path, error)) return OpenImageSequence(path, options);
  if (!fs::exists(path, error)) {
    throw Error(ErrorCode::kFileNotFound, "no such video file or image folder", {path, 0, ""});
  }
  if (!IsVideoFilePath(path)) {
    throw Error(ErrorCode::kInvalidArgument,
                "expected a video (.avi, .mp4, .mkv, .mov) or a folder of images", {path, 0, ""});
  }
  return OpenVideoFile(path, options);
}

MemoryFrameSource::MemoryFrameSource(std::string name, std::vector<cv::Mat> frames, double fps)
    : FrameSource(std::move(name)), frames_(std::move(frames)), fps_(fps) {
  for (const cv::Mat& frame : frames_) {
    ST_CHECK(frame.channels() == 1 && (frame.depth() == CV_8U || frame.depth() == CV_16U),
             "memory frames must be 8- or 16-bit single-channel");
    ST_CHECK(frame.size() == frames_.front().size() && frame.depth() == frames_.front().depth(),
             "memory frames must share size and depth");
  }
}

cv::Size MemoryFrameSource::FrameSize() const {
  return frames_.empty() ? cv::Size() : frames_.front().size();
}

int MemoryFrameSource::Depth() const { return frames_.empty() ? CV_8U : frames_.front().depth(); }

cv::Mat MemoryFrameSource::Frame(int index) {
  if (index < 0 || index >= FrameCount()) {
    throw Error(ErrorCode::kInvalidArgument,
                "frame " + std::to_string(index) + " is out of range: the source has " +
                    std::to_string(FrameCount()) + " frames",
                {path(), 0, ""});
  }
  return frames_[index];
}

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0;
  size_t j = 0;
  const auto is_digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      size_t a_end = i;
      size_t b_end = j;
      while (a_end < a.size() && is_digit(a[a_end])) ++a_end;
      while (b_end < b.size() && is_digit(b[b_end])) ++b_end;
      // Compare the numbers without leading zeros: longer is larger.
      size_t a_start = i;
      size_t b_start = j;
      while (a_start + 1 < a_end && a[a_start] == '0') ++a_start;
      while (b_start + 1 < b_end && b[b_start] == '0') ++b_start;
      const size_t a_length = a_end - a_start;
      const size_t b_length = b_end - b_start;
      if (a_length != b_length) return a_length < b_length;
      const int order = a.compare(a_start, a_length, b, b_start, b_length);
      if (order != 0) return order < 0;
      i = a_end;
      j = b_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return (a.size() - i) < (b.size() - j);
  return a < b;  // equal up to leading zeros: any consistent order
}

StereoSource::StereoSource(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right)
    : left_(std::move(left)), right_(std::move(right)) {
  ST_CHECK(left_ && right_, "a stereo source needs two sources");
  const int left_count = left_->FrameCount();
  const int right_count = right_->FrameCount();
  frame_count_ = std::min(left_count, right_count);
  if (left_count != right_count) {
    warnings_.push_back("the cameras have different lengths: left '" + left_->path() + "' has " +
                        std::to_string(left_count) + " frames, right '" + right_->path() +
                        "' has " + std::to_string(right_count) + "; using the common " +
                        std::to_string(frame_count_) + " frames");
  }
}

}  // namespace swarmtrack
