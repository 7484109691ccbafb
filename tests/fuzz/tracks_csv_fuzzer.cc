// ReadTracksCsv: the tracks CSV (formats.md), also used for ground truth.
#include "core/tracks/tracks_csv.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarmtrack::FuzzInputFile file("tracks.csv");
  const std::string& path = file.Write(data, size);
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadTracksCsv(path); });
  return 0;
}
