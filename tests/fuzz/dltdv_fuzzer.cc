// DLTdv point files: each input goes to the xypts reader (with a metric rig,
// so pairs are triangulated) and to the xyzpts reader (with and without a
// rig); a file is at most one of the two, the other rejects its header.
#include "core/geometry/protocol_rig.h"
#include "core/tracks/dltdv_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarmtrack::FuzzInputFile file("points.csv");
  static const swarmtrack::StereoRig rig = swarmtrack::MakeProtocolRig();
  const std::string& path = file.Write(data, size);
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadDltdvXypts(path, rig); });
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadDltdvXyzpts(path, &rig); });
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ReadDltdvXyzpts(path, nullptr); });
  return 0;
}
