#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace swarmtrack {

// Writes a file through a temporary sibling (`<path>.tmp<pid>-<n>`), fsync and
// a rename, so a crash, a kill or a failed write never leaves a half-written
// file under `path`: it holds either its old or its new content. `write`
// fills the stream. Every write, the fsync and the close are checked; on any
// failure (disk full, file size limit, missing or unwritable folder) the
// temporary file is removed, `path` is left as it was, and Error(kIo) names
// `path` and the system's reason. An existing file's permission bits are
// kept. An exception thrown by `write` is passed on after the same cleanup.
// Temporary files and kept copies left beside `path` by processes that were
// killed while saving it are removed first.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Makes the replacement of several files (a project and its data files) all
// or nothing: Keep(path) before each file is written keeps its current
// content aside (a hard link, or a copy where links are not possible);
// Commit() after the last write drops what was kept. Without Commit() (a
// later write failed), the destructor puts every kept file back and removes
// the files that did not exist before. A kill between the writes leaves the
// kept copies as `<path>.keep<pid>-<n>` beside the files.
class FileGroupReplacement {
 public:
  FileGroupReplacement() = default;
  FileGroupReplacement(const FileGroupReplacement&) = delete;
  FileGroupReplacement& operator=(const FileGroupReplacement&) = delete;
  ~FileGroupReplacement();

  // Throws Error(kIo) naming `path` when its content cannot be kept.
  void Keep(const std::string& path);
  void Commit();

 private:
  struct Kept {
    std::string path;
    std::string copy;  // empty: `path` did not exist
  };
  std::vector<Kept> kept_;
  bool committed_ = false;
};

}  // namespace swarmtrack
