#include "tests/fuzz/fuzz_support.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace swarmtrack {

FuzzInputFile::FuzzInputFile(const std::string& file_name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("swarmtrack_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  path_ = (dir / file_name).string();
}

FuzzInputFile::~FuzzInputFile() {
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(path_).parent_path(), ignored);
}

const std::string& FuzzInputFile::Write(const uint8_t* data, size_t size) {
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "cannot write the fuzz input file %s\n", path_.c_str());
    std::abort();
  }
  return path_;
}

}  // namespace swarmtrack
