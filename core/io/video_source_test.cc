#include "core/io/video_source.h"

#include "core/base/error.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <tbb/parallel_for.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

// A distinct 8-bit test frame: a gradient shifted by the frame index.
cv::Mat PatternFrame(int index, cv::Size size = {64, 48}) {
  cv::Mat frame(size, CV_8U);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      frame.at<uint8_t>(y, x) = static_cast<uint8_t>((x * 3 + y * 2 + index * 11) % 256);
    }
  }
  return frame;
}

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

class VideoSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("swarmtrack_video_source_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes frames as <folder>/<prefix><i><extension>, unpadded numbers.
  std::string WriteSequence(const std::string& folder, int count, const std::string& extension,
                            const std::function<cv::Mat(int)>& make) {
    fs::create_directories(dir_ / folder);
    for (int i = 0; i < count; ++i) {
      const std::string file = (dir_ / folder / ("frame" + std::to_string(i) + extension)).string();
      EXPECT_TRUE(cv::imwrite(file, make(i))) << file;
    }
    return Path(folder);
  }

  std::string WriteVideo(const std::string& name, int count, int fourcc) {
    const std::string path = Path(name);
    cv::VideoWriter writer(path, cv::CAP_FFMPEG, fourcc, 25, PatternFrame(0).size(), false);
    EXPECT_TRUE(writer.isOpened()) << path;
    for (int i = 0; i < count; ++i) writer.write(PatternFrame(i));
    writer.release();
    return path;
  }

  fs::path dir_;
};

template <typename Function>
Error CatchError(Function function) {
  try {
    function();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "expected an Error";
  return Error(ErrorCode::kInternal, "no error thrown");
}

TEST(NaturalLessTest, OrdersDigitRunsNumerically) {
  std::vector<std::string> names = {"f10.png", "f2.png",   "f1.png", "f002b.png",
                                    "e9.png",  "f100.png", "f02.png"};
  std::sort(names.begin(), names.end(), NaturalLess);
  const std::vector<std::string> expected = {"e9.png",    "f1.png",  "f02.png", "f2.png",
                                             "f002b.png", "f10.png", "f100.png"};
  EXPECT_EQ(names, expected);
}

TEST_F(VideoSourceTest, ImageSequenceUsesNaturalOrderAndRandomAccess) {
  const std::string folder =
      WriteSequence("seq", 12, ".png", [](int i) { return PatternFrame(i); });
  FrameSourceOptions options;
  options.cache_frames = 3;
  auto source = OpenFrameSource(folder, options);
  EXPECT_EQ(source->FrameCount(), 12);
  EXPECT_EQ(source->FrameSize(), cv::Size(64, 48));
  EXPECT_EQ(source->Depth(), CV_8U);
  EXPECT_EQ(source->Fps(), 0);
  EXPECT_EQ(source->path(), folder);
  for (int index : {0, 1, 2, 11, 10, 2, 1, 5, 5, 9}) {
    EXPECT_TRUE(SameImage(source->Frame(index), PatternFrame(index))) << "frame " << index;
  }
}

TEST_F(VideoSourceTest, ImageSequenceReadsConcurrently) {
  const std::string folder =
      WriteSequence("seq", 24, ".png", [](int i) { return PatternFrame(i); });
  FrameSourceOptions options;
  options.cache_frames = 5;
  auto source = OpenFrameSource(folder, options);
  ASSERT_TRUE(source->SupportsConcurrentReads());
  std::atomic<int> wrong{0};
  tbb::parallel_for(0, 200, [&](int k) {
    const int index = (k * 7) % 24;
    if (!SameImage(source->Frame(index), PatternFrame(index))) ++wrong;
  });
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_FALSE(OpenFrameSource(WriteVideo("v.avi", 3, cv::VideoWriter::fourcc('F', 'F', 'V', '1')))
                   ->SupportsConcurrentReads());
}

TEST_F(VideoSourceTest, FrameOffsetSkipsLeadingFrames) {
  const std::string folder = WriteSequence("seq", 6, ".png", [](int i) { return PatternFrame(i); });
  FrameSourceOptions options;
  options.frame_offset = 2;
  auto source = OpenFrameSource(folder, options);
  EXPECT_EQ(source->FrameCount(), 4);
  EXPECT_TRUE(SameImage(source->Frame(0), PatternFrame(2)));
  EXPECT_TRUE(SameImage(source->Frame(3), PatternFrame(5)));
  EXPECT_EQ(CatchError([&] { source->Frame(4); }).code(), ErrorCode::kInvalidArgument);

  options.frame_offset = 6;
  EXPECT_EQ(CatchError([&] { OpenFrameSource(folder, options); }).code(),
            ErrorCode::kInvalidArgument);
  options.frame_offset = -1;
  EXPECT_FALSE(options.Validate().empty());
}

TEST_F(VideoSourceTest, ColourImagesAreConvertedToGray) {
  const auto colour = [](int i) {
    cv::Mat bgr(48, 64, CV_8UC3, cv::Scalar(10 * i, 100, 200 - 5 * i));
    return bgr;
  };
  const std::string folder = WriteSequence("colour", 3, ".png", colour);
  auto source = OpenFrameSource(folder);
  for (int i = 0; i < 3; ++i) {
    cv::Mat expected;
    cv::cvtColor(colour(i), expected, cv::COLOR_BGR2GRAY);
    const cv::Mat frame = source->Frame(i);
    EXPECT_EQ(frame.type(), CV_8UC1);
    EXPECT_TRUE(SameImage(frame, expected)) << "frame " << i;
  }
}

TEST_F(VideoSourceTest, SixteenBitTiffKeepsItsValues) {
  const auto make = [](int i) {
    cv::Mat frame(48, 64, CV_16U);
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 64; ++x)
        frame.at<uint16_t>(y, x) = static_cast<uint16_t>(1000 * i + 700 * x + y);
    }
    return frame;
  };
  const std::string folder = WriteSequence("tiff16", 4, ".tif", make);
  auto source = OpenFrameSource(folder);
  EXPECT_EQ(source->Depth(), CV_16U);
  for (int i = 3; i >= 0; --i) EXPECT_TRUE(SameImage(source->Frame(i), make(i))) << "frame " << i;
}

TEST_F(VideoSourceTest, JpegSequenceReadsApproximately) {
  const std::string folder = WriteSequence(
      "jpeg", 3, ".jpg", [](int i) { return cv::Mat(48, 64, CV_8U, cv::Scalar(50 + 60 * i)); });
  auto source = OpenFrameSource(folder);
  ASSERT_EQ(source->FrameCount(), 3);
  EXPECT_NEAR(cv::mean(source->Frame(2))[0], 170, 2);
}

TEST_F(VideoSourceTest, LosslessVideoGivesTheWrittenFramesInAnyOrder) {
  const std::string path = WriteVideo("video.avi", 20, cv::VideoWriter::fourcc('F', 'F', 'V', '1'));
  for (int cache_frames : {0, 4}) {
    FrameSourceOptions options;
    options.cache_frames = cache_frames;
    auto source = OpenFrameSource(path, options);
    EXPECT_EQ(source->FrameCount(), 20);
    EXPECT_EQ(source->FrameSize(), cv::Size(64, 48));
    EXPECT_DOUBLE_EQ(source->Fps(), 25);
    for (int index : {0, 1, 2, 15, 3, 19, 18, 7, 8, 9, 2}) {
      EXPECT_TRUE(SameImage(source->Frame(index), PatternFrame(index)))
          << "frame " << index << " cache " << cache_frames;
    }
  }
  FrameSourceOptions offset;
  offset.frame_offset = 5;
  auto shifted = OpenFrameSource(path, offset);
  EXPECT_EQ(shifted->FrameCount(), 15);
  EXPECT_TRUE(SameImage(shifted->Frame(0), PatternFrame(5)));
  EXPECT_TRUE(SameImage(shifted->Frame(14), PatternFrame(19)));
}

TEST_F(VideoSourceTest, OpensMp4MkvAndMovContainers) {
  struct Container {
    const char* file;
    int fourcc;
    double tolerance;  // mean absolute grey-level error of lossy codecs
  };
  for (const Container& container :
       {Container{"video.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 0},
        Container{"video.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 6},
        Container{"video.mov", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 6}}) {
    const std::string path = WriteVideo(container.file, 12, container.fourcc);
    auto source = OpenFrameSource(path);
    EXPECT_EQ(source->FrameCount(), 12) << container.file;
    EXPECT_EQ(source->FrameSize(), cv::Size(64, 48)) << container.file;
    for (int index : {0, 7, 3, 11}) {
      const cv::Mat frame = source->Frame(index);
      EXPECT_LE(cv::norm(frame, PatternFrame(index), cv::NORM_L1) / frame.total(),
                container.tolerance)
          << container.file << " frame " << index;
    }
  }
}

TEST_F(VideoSourceTest, MissingInputIsFileNotFound) {
  const Error video = CatchError([&] { OpenFrameSource(Path("missing.avi")); });
  EXPECT_EQ(video.code(), ErrorCode::kFileNotFound);
  EXPECT_NE(std::string(video.what()).find("missing.avi"), std::string::npos);
  EXPECT_EQ(CatchError([&] { OpenImageSequence(Path("no_folder")); }).code(),
            ErrorCode::kFileNotFound);
  EXPECT_EQ(CatchError([&] { OpenVideoFile(Path("missing.mp4")); }).code(),
            ErrorCode::kFileNotFound);
}

TEST_F(VideoSourceTest, UnsupportedOrEmptyInputIsRejected) {
  std::ofstream(Path("notes.txt")) << "not a video";
  EXPECT_EQ(CatchError([&] { OpenFrameSource(Path("notes.txt")); }).code(),
            ErrorCode::kInvalidArgument);
  fs::create_directories(dir_ / "empty");
  std::ofstream(Path("empty/readme.txt")) << "no images here";
  EXPECT_EQ(CatchError([&] { OpenFrameSource(Path("empty")); }).code(), ErrorCode::kValidation);
}

TEST_F(VideoSourceTest, ZeroLengthVideoIsRejected) {
  std::ofstream(Path("zero_bytes.avi"));  // an empty file
  const Error empty = CatchError([&] { OpenFrameSource(Path("zero_bytes.avi")); });
  EXPECT_EQ(empty.code(), ErrorCode::kParse);
  EXPECT_NE(std::string(empty.what()).find("zero_bytes.avi"), std::string::npos);

  const std::string no_frames =
      WriteVideo("no_frames.avi", 0, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  const Error error = CatchError([&] { OpenFrameSource(no_frames); });
  EXPECT_EQ(error.code(), ErrorCode::kValidation) << error.what();
  EXPECT_NE(std::string(error.what()).find("no_frames.avi"), std::string::npos);
}

TEST_F(VideoSourceTest, CorruptFrameIsReportedWithItsIndex) {
  const std::string folder = WriteSequence("seq", 6, ".png", [](int i) { return PatternFrame(i); });
  // Frame 3 is truncated half-way: the header is intact, the data is not.
  const fs::path corrupt = dir_ / "seq" / "frame3.png";
  const auto size = fs::file_size(corrupt);
  fs::resize_file(corrupt, size / 2);
  auto source = OpenFrameSource(folder);
  EXPECT_TRUE(SameImage(source->Frame(2), PatternFrame(2)));
  const Error error = CatchError([&] { source->Frame(3); });
  EXPECT_EQ(error.code(), ErrorCode::kParse);
  EXPECT_NE(std::string(error.what()).find("frame 3"), std::string::npos) << error.what();
  EXPECT_NE(std::string(error.what()).find("frame3.png"), std::string::npos) << error.what();
  EXPECT_TRUE(SameImage(source->Frame(4), PatternFrame(4)));

  // Garbage bytes in place of the first image fail on open.
  std::ofstream(dir_ / "seq" / "frame0.png", std::ios::trunc) << "garbage";
  const Error first = CatchError([&] { OpenFrameSource(folder); });
  EXPECT_EQ(first.code(), ErrorCode::kParse);
  EXPECT_NE(std::string(first.what()).find("frame 0"), std::string::npos) << first.what();
}

TEST_F(VideoSourceTest, TruncatedVideoReportsTheLostFrames) {
  const std::string path = WriteVideo("cut.avi", 20, cv::VideoWriter::fourcc('F', 'F', 'V', '1'));
  fs::resize_file(path, fs::file_size(path) / 2);
  auto source = OpenFrameSource(path);
  ASSERT_EQ(source->FrameCount(), 20);  // the header still says 20
  const Error error = CatchError([&] { source->Frame(15); });
  EXPECT_EQ(error.code(), ErrorCode::kParse);
  EXPECT_NE(std::string(error.what()).find("frame 15"), std::string::npos) << error.what();
  EXPECT_NE(std::string(error.what()).find("cut.avi"), std::string::npos) << error.what();
  // Whole frames before the cut still read correctly after the failure (the
  // file keeps frames 0..2 whole; FFmpeg conceals the cut frame 3).
  EXPECT_TRUE(SameImage(source->Frame(1), PatternFrame(1)));
  EXPECT_TRUE(SameImage(source->Frame(2), PatternFrame(2)));
}

// Once reading from the start has met the end of the data, every later
// frame fails at once with the same reason instead of decoding the readable
// part again, so a long truncated video does not take quadratic time.
TEST_F(VideoSourceTest, TruncatedVideoNamesWhereItsDataEnds) {
  const std::string path = WriteVideo("cut.avi", 60, cv::VideoWriter::fourcc('F', 'F', 'V', '1'));
  fs::resize_file(path, fs::file_size(path) / 3);
  auto source = OpenFrameSource(path);
  ASSERT_EQ(source->FrameCount(), 60);
  int first_lost = -1;
  std::string reason;
  for (int frame = 0; frame < 60; ++frame) {
    try {
      source->Frame(frame);
      EXPECT_EQ(first_lost, -1) << "frame " << frame << " read after a lost frame";
    } catch (const Error& error) {
      if (first_lost < 0) first_lost = frame;
      reason = error.what();
    }
  }
  ASSERT_GT(first_lost, 0);
  EXPECT_LT(first_lost, 60);
  EXPECT_NE(reason.find("cannot decode frame 59: the video ends after file frame " +
                        std::to_string(first_lost - 1) + " although its header says 60 frames"),
            std::string::npos)
      << reason;
  // Frames before the end still read after the failures.
  EXPECT_TRUE(SameImage(source->Frame(0), PatternFrame(0)));
}

TEST_F(VideoSourceTest, FrameOfAnotherSizeOrDepthIsRejected) {
  const std::string folder = WriteSequence("seq", 5, ".png", [](int i) {
    return i == 4 ? PatternFrame(i, {32, 48}) : PatternFrame(i);
  });
  cv::imwrite(Path("seq/frame2.png"), cv::Mat(48, 64, CV_16U, cv::Scalar(5)));
  auto source = OpenFrameSource(folder);
  const Error size = CatchError([&] { source->Frame(4); });
  EXPECT_EQ(size.code(), ErrorCode::kValidation);
  EXPECT_NE(std::string(size.what()).find("frame 4"), std::string::npos) << size.what();
  EXPECT_NE(std::string(size.what()).find("32x48"), std::string::npos) << size.what();
  const Error depth = CatchError([&] { source->Frame(2); });
  EXPECT_EQ(depth.code(), ErrorCode::kValidation);
  EXPECT_NE(std::string(depth.what()).find("16-bit"), std::string::npos) << depth.what();
}

// The rig against the images is RigImageMismatch's (core/project/rig_fit.h).
TEST_F(VideoSourceTest, StereoSourceUsesTheCommonRange) {
  std::vector<cv::Mat> twelve;
  std::vector<cv::Mat> ten;
  for (int i = 0; i < 12; ++i) twelve.push_back(PatternFrame(i));
  for (int i = 0; i < 10; ++i) ten.push_back(PatternFrame(i, {80, 48}));
  StereoSource stereo(std::make_unique<MemoryFrameSource>("L", twelve),
                      std::make_unique<MemoryFrameSource>("R", ten));
  EXPECT_EQ(stereo.FrameCount(), 10);
  ASSERT_EQ(stereo.warnings().size(), 1u);
  const std::string& warning = stereo.warnings().front();
  EXPECT_NE(warning.find("12"), std::string::npos) << warning;
  EXPECT_NE(warning.find("10"), std::string::npos) << warning;
}

}  // namespace
}  // namespace swarmtrack
