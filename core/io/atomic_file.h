#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace swarmtrack {

// Writes a file through a temporary sibling and a rename, so a crash or a
// failed write never leaves a half-written file under `path`. `write` fills
// the stream; throws Error(kIo) when the file cannot be written or renamed.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace swarmtrack
