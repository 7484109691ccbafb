#pragma once

#include "core/base/error.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace swarmtrack {

// The fuzz input as a file, for readers that take a path. One file per
// process (libFuzzer's -jobs/-workers run several processes), overwritten on
// every input, removed at exit. The folder is $TMPDIR (./test --fuzz points
// it at a tmpfs when there is one) or the system's temporary folder.
class FuzzInputFile {
 public:
  // `file_name` is the name the reader sees, e.g. "rig.yml": readers may
  // look at the extension.
  explicit FuzzInputFile(const std::string& file_name);
  ~FuzzInputFile();
  FuzzInputFile(const FuzzInputFile&) = delete;
  FuzzInputFile& operator=(const FuzzInputFile&) = delete;

  // Replaces the file's content with the input; returns the path.
  const std::string& Write(const uint8_t* data, size_t size);

 private:
  std::string path_;
};

// The reader contract for a bad file: an Error that is not kInternal. Any
// other exception escapes to libFuzzer (std::terminate = a finding); an
// Error(kInternal) is a broken invariant reached from user input, also a
// finding, so it aborts with the message.
template <typename Function>
void ExpectReaderContract(Function function) {
  try {
    function();
  } catch (const Error& error) {
    if (error.code() == ErrorCode::kInternal) {
      std::fprintf(stderr, "internal error from user input: %s\n", error.what());
      std::abort();
    }
  }
}

}  // namespace swarmtrack
