// ImportDltCoefficients: the 11-coefficient DLT CSV of easyWand, Argus and DLTdv.
#include "core/calibration/rig_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static swarmtrack::FuzzInputFile file("dlt_coefficients.csv");
  const std::string& path = file.Write(data, size);
  swarmtrack::ExpectReaderContract([&] { swarmtrack::ImportDltCoefficients(path, 1280, 1024); });
  return 0;
}
