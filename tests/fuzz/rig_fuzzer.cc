// ReadRig on any file: native rig.yml/.xml/.json, OpenCV stereo, projection
// matrices and F-only files (cv::FileStorage picks YAML, XML or JSON from the
// content, ReadRig the calibration format from the keys).
#include "core/calibration/rig_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarmtrack::FuzzInputFile file("rig.yml");
  const std::string& path = file.Write(data, size);
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadRig(path); });
  return 0;
}
