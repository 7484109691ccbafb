#pragma once

#include <filesystem>
#include <string>

namespace swarmtrack::cli_test {

// What a run of the swarmtrack executable printed, and how it ended.
struct Output {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string out, err;
};

std::string ReadFile(const std::filesystem::path& path);

// An empty folder for one test: <tmp>/swarmtrack_cli_<suite>_<pid>/<name>,
// so parallel ctest runs and repeated runs never see each other's files.
std::filesystem::path ScratchDir(const std::string& suite, const std::string& name);

// Runs `swarmtrack <arguments>` (arguments already quoted as the shell needs)
// and captures stdout and stderr through files in scratch_dir.
Output RunSwarmtrack(const std::string& arguments, const std::filesystem::path& scratch_dir);

// Like RunSwarmtrack, with the file size limit (RLIMIT_FSIZE) set to
// `max_file_bytes` and SIGXFSZ ignored, so writing more fails with EFBIG the
// way a full disk fails with ENOSPC (for root too).
Output RunSwarmtrackWithFileSizeLimit(const std::string& arguments,
                                      const std::filesystem::path& scratch_dir,
                                      long max_file_bytes);

}  // namespace swarmtrack::cli_test
