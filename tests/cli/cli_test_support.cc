#include "tests/cli/cli_test_support.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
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

Output RunSwarmtrack(const std::string& arguments, const std::filesystem::path& scratch_dir) {
  const std::filesystem::path out_path = scratch_dir / "stdout.txt";
  const std::filesystem::path err_path = scratch_dir / "stderr.txt";
  const std::string command = std::string("\"") + SWARMTRACK_EXECUTABLE + "\" " + arguments +
                              " >\"" + out_path.string() + "\" 2>\"" + err_path.string() + "\"";
  const int status = std::system(command.c_str());
  Output output;
  output.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.out = ReadFile(out_path);
  output.err = ReadFile(err_path);
  return output;
}

}  // namespace swarmtrack::cli_test
