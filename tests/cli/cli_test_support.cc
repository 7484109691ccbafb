#include "tests/cli/cli_test_support.h"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace swarmtrack::cli_test {

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path ScratchDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("swarmtrack_cli_" + suite + "_" + std::to_string(getpid())) /
                                    name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {

std::string ShellCommand(const std::string& arguments, const std::filesystem::path& scratch_dir) {
  return std::string("\"") + SWARMTRACK_EXECUTABLE + "\" " + arguments + " >\"" +
         (scratch_dir / "stdout.txt").string() + "\" 2>\"" + (scratch_dir / "stderr.txt").string() +
         "\"";
}

Output Collect(int status, const std::filesystem::path& scratch_dir) {
  Output output;
  output.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.out = ReadFile(scratch_dir / "stdout.txt");
  output.err = ReadFile(scratch_dir / "stderr.txt");
  return output;
}

}  // namespace

Output RunSwarmtrackWithFileSizeLimit(const std::string& arguments,
                                      const std::filesystem::path& scratch_dir,
                                      long max_file_bytes) {
  const std::string command = ShellCommand(arguments, scratch_dir);
  const pid_t child = fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
    rlimit limit{};
    getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = static_cast<rlim_t>(max_file_bytes);
    setrlimit(RLIMIT_FSIZE, &limit);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) != child) return {};
  return Collect(status, scratch_dir);
}

Output RunSwarmtrack(const std::string& arguments, const std::filesystem::path& scratch_dir) {
  return Collect(std::system(ShellCommand(arguments, scratch_dir).c_str()), scratch_dir);
}

}  // namespace swarmtrack::cli_test
