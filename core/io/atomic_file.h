#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace swarmtrack {

// Writes a file through a temporary sibling (`<path>.tmp<pid>-<n>`), fsync and
// a rename, so a crash, a kill or a failed write never leaves a half-written
// file under `path`: it holds either its old or its new content. `write`
// fills the stream. Every write, the fsync and the close are checked; on any
// failure (disk full, file size limit, missing or unwritable folder) the
// temporary file is removed, `path` is left as it was, and Error(kIo) names
// `path` and the system's reason. An existing file's permission bits are
// kept. An exception thrown by `write` is passed on after the same cleanup.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace swarmtrack
