// ReadTracksJson: the JSON tracks export (core/tracks/tracks_json.h).
#include "core/tracks/tracks_json.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarmtrack::FuzzInputFile file("tracks.json");
  const std::string& path = file.Write(data, size);
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadTracksJson(path); });
  return 0;
}
