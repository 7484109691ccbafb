#include "core/io/atomic_file.h"

#include "core/io/error.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace swarmtrack {
namespace {

// Unique within the process. Two processes writing the same path at once is
// a user error that the rename still resolves to one complete file.
std::string TemporaryPath(const std::string& path) {
  static std::atomic<int> counter{0};
  return path + ".tmp" + std::to_string(counter.fetch_add(1));
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = TemporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw Error(ErrorCode::kIo, "cannot open the file for writing", {path, 0, ""});
    }
    try {
      write(out);
    } catch (...) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw Error(ErrorCode::kIo, "writing the file failed (disk full?)", {path, 0, ""});
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(ErrorCode::kIo, "cannot replace the file: " + error.message(), {path, 0, ""});
  }
}

}  // namespace swarmtrack
