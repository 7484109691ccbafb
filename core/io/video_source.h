#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace swarmtrack {

// A camera's frames, from a video file, an image sequence or memory.
// Frame indices are synchronized indices: frame i is the file's frame
// i + frame_offset, so FrameCount() excludes the skipped leading frames.
// Frames are single-channel CV_8U or CV_16U; colour input is converted to gray.
// Frame() throws Error naming the file and the frame index when a frame cannot
// be read (kParse for undecodable data, kValidation for a frame whose size or
// depth differs from the first frame, kInvalidArgument for an index out of range).
// Sources are not thread-safe unless SupportsConcurrentReads() says so.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  virtual int FrameCount() const = 0;
  virtual cv::Size FrameSize() const = 0;
  // Frames per second as stored in the file; 0 when unknown (image sequences).
  virtual double Fps() const = 0;
  // CV_8U or CV_16U, as Frame() returns.
  virtual int Depth() const = 0;
  // The returned Mat may share memory with the cache: clone it before writing.
  virtual cv::Mat Frame(int index) = 0;
  // True when Frame() may be called from several threads at once, in any
  // order, at no extra cost (image sequences, memory). Video decoders have
  // state and are read by one thread in order.
  virtual bool SupportsConcurrentReads() const { return false; }

  const std::string& path() const { return path_; }

 protected:
  explicit FrameSource(std::string path) : path_(std::move(path)) {}

 private:
  std::string path_;
};

struct FrameSourceOptions {
  // Leading frames of the file to skip, for stereo synchronization.
  int frame_offset = 0;
  // Decoded frames kept for random access (least recently used evicted).
  int cache_frames = 16;

  std::vector<std::string> Validate() const;
};

// True for the file extensions OpenFrameSource treats as videos
// (.avi .mp4 .mkv .mov, any case).
bool IsVideoFilePath(const std::string& path);

// Opens a video file through cv::VideoCapture. Sequential reads continue
// decoding without seeking; other reads seek. Throws kFileNotFound for a
// missing file, kParse when no backend can open it, kValidation when it holds
// no frames.
std::unique_ptr<FrameSource> OpenVideoFile(const std::string& path,
                                           const FrameSourceOptions& options = {});

// Opens a folder of numbered PNG/TIFF/JPEG images, sorted naturally by the
// numbers in their names (frame2 before frame10). The first image fixes size
// and depth. Throws kFileNotFound for a missing folder, kValidation when it
// holds no images, kParse when the first image cannot be decoded.
std::unique_ptr<FrameSource> OpenImageSequence(const std::string& folder,
                                               const FrameSourceOptions& options = {});

// A folder opens as an image sequence, a video extension as a video file.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& path,
                                             const FrameSourceOptions& options = {});

// Frames held in memory (tests, benchmarks, generated data). All frames must
// share size and depth (8U or 16U, one channel).
class MemoryFrameSource : public FrameSource {
 public:
  MemoryFrameSource(std::string name, std::vector<cv::Mat> frames, double fps = 0);

  int FrameCount() const override { return static_cast<int>(frames_.size()); }
  cv::Size FrameSize() const override;
  double Fps() const override { return fps_; }
  int Depth() const override;
  cv::Mat Frame(int index) override;
  bool SupportsConcurrentReads() const override { return true; }

 private:
  std::vector<cv::Mat> frames_;
  double fps_;
};

// Natural order of file names: digit runs compare as numbers.
bool NaturalLess(const std::string& a, const std::string& b);

// Two synchronized cameras. Sources of different lengths are cut to the common
// range, with a warning giving both lengths.
class StereoSource {
 public:
  StereoSource(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right);

  int FrameCount() const { return frame_count_; }
  FrameSource& left() { return *left_; }
  FrameSource& right() { return *right_; }
  const FrameSource& left() const { return *left_; }
  const FrameSource& right() const { return *right_; }
  // Notes for the user, e.g. about lengths that differ.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::unique_ptr<FrameSource> left_;
  std::unique_ptr<FrameSource> right_;
  int frame_count_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace swarmtrack
