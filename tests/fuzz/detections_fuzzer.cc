// ReadDetectionsCsv: a camera's detections CSV (formats.md).
#include "core/io/detections.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarmtrack::FuzzInputFile file("detections.csv");
  const std::string& path = file.Write(data, size);
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadDetectionsCsv(path); });
  return 0;
}
