#include "core/io/atomic_file.h"

#include "core/io/error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>

namespace swarmtrack {
namespace {

// Unique within the machine: the pid separates processes, the counter the
// writes of one process (two threads may save different files at once).
std::string UniqueSibling(const std::string& path, const char* kind) {
  static std::atomic<int> counter{0};
  return path + kind + std::to_string(getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

std::string TemporaryPath(const std::string& path) { return UniqueSibling(path, ".tmp"); }

[[noreturn]] void Fail(const std::string& path, const std::string& what, int error_number) {
  throw Error(ErrorCode::kIo, what + ": " + std::strerror(error_number), {path, 0, ""});
}

// A stream buffer on a file descriptor that throws Error(kIo) with the
// system's reason at the first failed write (std::ofstream keeps errno to
// itself), so a long streamed write stops as soon as the disk is full.
class DescriptorBuffer : public std::streambuf {
 public:
  DescriptorBuffer(int fd, const std::string& path) : fd_(fd), path_(path) {
    setp(buffer_, buffer_ + sizeof(buffer_));
  }

 protected:
  int_type overflow(int_type c) override {
    sync();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int sync() override {
    const char* data = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t written = ::write(fd_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        Fail(path_, "writing the file failed", errno);
      }
      data += written;
      left -= static_cast<size_t>(written);
    }
    setp(buffer_, buffer_ + sizeof(buffer_));
    return 0;
  }

 private:
  int fd_;
  const std::string& path_;
  char buffer_[1 << 16];
};

// Makes the rename durable; a folder that cannot be opened (rare) only loses
// durability, not atomicity, so it is not an error.
void SyncParentFolder(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) parent = ".";
  const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = TemporaryPath(path);
  struct stat existing {};
  const bool replaces = ::stat(path.c_str(), &existing) == 0;
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) Fail(path, "cannot create a file in its folder", errno);
  bool closed = false;
  const auto discard = [&] {
    if (!closed) ::close(fd);
    ::unlink(temporary.c_str());
  };
  if (replaces) ::fchmod(fd, existing.st_mode & 07777);

  DescriptorBuffer buffer(fd, path);
  std::ostream out(&buffer);
  // The buffer's Error comes out of the first failed << instead of a badbit.
  out.exceptions(std::ios::badbit);
  try {
    write(out);
    out.flush();
  } catch (...) {
    discard();
    throw;
  }
  if (::fsync(fd) != 0) {
    const int error_number = errno;
    discard();
    Fail(path, "writing the file to disk failed", error_number);
  }
  closed = true;
  if (::close(fd) != 0) {
    const int error_number = errno;
    discard();
    Fail(path, "closing the file failed", error_number);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    discard();
    Fail(path, "cannot replace the file", error_number);
  }
  SyncParentFolder(path);
}

FileGroupReplacement::~FileGroupReplacement() {
  if (committed_) return;
  // Newest first, in case a path was kept twice.
  for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
    if (it->copy.empty()) {
      ::unlink(it->path.c_str());
    } else {
      // A path that was not replaced is still the same file as its link,
      // and rename() between two links of one file succeeds doing nothing.
      if (::rename(it->copy.c_str(), it->path.c_str()) == 0) ::unlink(it->copy.c_str());
    }
  }
}

void FileGroupReplacement::Keep(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    kept_.push_back({path, ""});
    return;
  }
  if (!std::filesystem::is_regular_file(path, error)) {
    throw Error(ErrorCode::kIo, "cannot replace it: it is not a regular file", {path, 0, ""});
  }
  const std::string copy = UniqueSibling(path, ".keep");
  if (::link(path.c_str(), copy.c_str()) != 0) {
    std::filesystem::copy_file(path, copy, error);
    if (error) {
      throw Error(ErrorCode::kIo, "cannot keep a copy before replacing it: " + error.message(),
                  {path, 0, ""});
    }
  }
  kept_.push_back({path, copy});
}

void FileGroupReplacement::Commit() {
  committed_ = true;
  for (const Kept& kept : kept_) {
    if (!kept.copy.empty()) ::unlink(kept.copy.c_str());
  }
}

}  // namespace swarmtrack
