// ParseProject: the text of a .swarmproj file (docs/project-format.md).
#include "core/project/project.h"
#include "tests/fuzz/fuzz_support.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  swarmtrack::ExpectReaderContract(
      [&] { swarmtrack::ParseProject(text, "/fuzz/projects/experiment.swarmproj"); });
  return 0;
}
