#include "core/io/atomic_file.h"

#include "core/base/error.h"

#include <atomic>
#include <cerrno>
#include <csignal>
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

// The pid in "<name><kind><pid>-<n>", or -1 when `entry` is not such a sibling.
long SiblingPid(const std::string& entry, const std::string& name, const std::string& kind) {
  const std::string prefix = name + kind;
  if (entry.compare(0, prefix.size(), prefix) != 0) return -1;
  const size_t dash = entry.find('-', prefix.size());
  if (dash == std::string::npos || dash == prefix.size() || dash + 1 == entry.size()) return -1;
  const std::string pid = entry.substr(prefix.size(), dash - prefix.size());
  const std::string count = entry.substr(dash + 1);
  const auto digits = [](const std::string& text) {
    return text.size() <= 9 && text.find_first_not_of("0123456789") == std::string::npos;
  };
  return digits(pid) && digits(count) ? std::stol(pid) : -1;
}

// A process killed in the middle of a save leaves its temporary file (and a
// group save its kept copies) beside the file; the next save of the same
// file removes those of processes that no longer exist.
void RemoveStaleSiblings(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path file(path);
  const std::string name = file.filename().string();
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string entry = it->path().filename().string();
    for (const char* kind : {".tmp", ".keep"}) {
      const long pid = SiblingPid(entry, name, kind);
      if (pid <= 0 || pid == getpid()) continue;
      if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
        ::unlink(it->path().c_str());
      }
    }
  }
}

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
  RemoveStaleSiblings(path);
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
