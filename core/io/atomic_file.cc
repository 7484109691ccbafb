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
std::string TemporaryPath(const std::string& path) {
  static std::atomic<int> counter{0};
  return path + ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

// A stream buffer on a file descriptor that remembers the first failed
// write's errno, which std::ofstream does not expose.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof(buffer_)); }

  // errno of the first failed write; 0 while all succeeded.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (sync() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int sync() override {
    if (error_ != 0) return -1;
    const char* data = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t written = ::write(fd_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return -1;
      }
      data += written;
      left -= static_cast<size_t>(written);
    }
    setp(buffer_, buffer_ + sizeof(buffer_));
    return 0;
  }

 private:
  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

[[noreturn]] void Fail(const std::string& path, const std::string& what, int error_number) {
  throw Error(ErrorCode::kIo, what + ": " + std::strerror(error_number), {path, 0, ""});
}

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

  DescriptorBuffer buffer(fd);
  std::ostream out(&buffer);
  try {
    write(out);
  } catch (...) {
    discard();
    throw;
  }
  out.flush();
  if (buffer.error() != 0 || !out) {
    const int error_number = buffer.error() != 0 ? buffer.error() : EIO;
    discard();
    Fail(path, "writing the file failed", error_number);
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

}  // namespace swarmtrack
