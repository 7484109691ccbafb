// Encodes a folder of numbered 8-bit frames (swarmtrack simulate --render)
// as a video, for the encoding table of docs/benchmarks.md ("Detection on
// compressed video"). Not a benchmark: a helper the table's commands use.
//
//   encode_frames IN_FOLDER OUT_VIDEO CODEC [QUALITY]
//
// CODEC: mjpg (FFmpeg backend, OpenCV's default quality), mjpg-opencv
// (OpenCV's own MJPEG writer; QUALITY 1..100 through VIDEOWRITER_PROP_QUALITY,
// default 95), ffv1, avc1 / h264 (FFmpeg; QUALITY, when given, through
// VIDEOWRITER_PROP_QUALITY).
#include "core/io/video_source.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: encode_frames IN_FOLDER OUT_VIDEO CODEC [QUALITY]\n");
    return 2;
  }
  const std::string codec = argv[3];
  const double quality = argc > 4 ? std::atof(argv[4]) : -1;
  auto source = swarmtrack::OpenImageSequence(argv[1]);
  int api = cv::CAP_FFMPEG;
  int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (codec == "mjpg-opencv") {
    api = cv::CAP_OPENCV_MJPEG;
  } else if (codec == "ffv1") {
    fourcc = cv::VideoWriter::fourcc('F', 'F', 'V', '1');
  } else if (codec == "avc1") {
    fourcc = cv::VideoWriter::fourcc('a', 'v', 'c', '1');
  } else if (codec == "h264") {
    fourcc = cv::VideoWriter::fourcc('H', '2', '6', '4');
  } else if (codec != "mjpg") {
    std::fprintf(stderr, "unknown codec %s\n", codec.c_str());
    return 2;
  }
  cv::VideoWriter writer(argv[2], api, fourcc, 100.0, source->FrameSize(), /*isColor=*/true);
  if (!writer.isOpened()) {
    std::fprintf(stderr, "this OpenCV build cannot write %s to %s\n", codec.c_str(), argv[2]);
    return 1;
  }
  if (quality > 0 && !writer.set(cv::VIDEOWRITER_PROP_QUALITY, quality)) {
    std::fprintf(stderr, "the %s writer ignores VIDEOWRITER_PROP_QUALITY\n", codec.c_str());
  }
  // Colour frames, as camera software writes them: OpenCV's own MJPEG writer
  // produces undecodable gray frames.
  cv::Mat colour;
  for (int f = 0; f < source->FrameCount(); ++f) {
    cv::cvtColor(source->Frame(f), colour, cv::COLOR_GRAY2BGR);
    writer.write(colour);
  }
  return 0;
}
