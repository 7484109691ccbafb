#include "core/io/atomic_file.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> FolderEntries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// `size` bytes of lines that all start with `tag`, so a mix of two contents
// is detected.
std::string Content(char tag, size_t size) {
  std::string text;
  text.reserve(size);
  while (text.size() < size) text += std::string(1, tag) + "0123456789abcdefghij\n";
  text.resize(size);
  return text;
}

void WriteText(const std::string& path, const std::string& text) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << text; });
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("swarmtrack_atomic_file_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

template <typename Function>
Error CatchError(Function function) {
  try {
    function();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "expected an Error";
  return Error(ErrorCode::kInternal, "no error thrown");
}

TEST_F(AtomicFileTest, ReplacesTheFileAndLeavesNothingElse) {
  const std::string path = Path("out.csv");
  WriteText(path, "old\n");
  WriteText(path, Content('n', 200000));
  EXPECT_EQ(ReadAll(path), Content('n', 200000));
  EXPECT_EQ(FolderEntries(dir_), std::vector<std::string>{"out.csv"});
}

TEST_F(AtomicFileTest, KeepsThePermissionBitsOfTheFileItReplaces) {
  const std::string path = Path("out.csv");
  WriteText(path, "old\n");
  ASSERT_EQ(chmod(path.c_str(), 0640), 0);
  WriteText(path, "new\n");
  struct stat info {};
  ASSERT_EQ(stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
}

TEST_F(AtomicFileTest, WriterExceptionKeepsTheOldFile) {
  const std::string path = Path("out.csv");
  WriteText(path, "old\n");
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << Content('x', 100000);
                                     throw Error(ErrorCode::kCancelled, "stopped");
                                   }),
               Error);
  EXPECT_EQ(ReadAll(path), "old\n");
  EXPECT_EQ(FolderEntries(dir_), std::vector<std::string>{"out.csv"});
}

// A folder that is a regular file fails with ENOTDIR, also for root (where
// chmod would not stop the write).
TEST_F(AtomicFileTest, FolderThatIsAFileIsAnIoErrorNamingThePath) {
  WriteText(Path("plain"), "a file\n");
  const std::string path = Path("plain/out.csv");
  const Error error = CatchError([&] { WriteText(path, "new\n"); });
  EXPECT_EQ(error.code(), ErrorCode::kIo);
  EXPECT_EQ(error.location().file, path);
  EXPECT_NE(error.message().find("Not a directory"), std::string::npos) << error.what();
  EXPECT_EQ(ReadAll(Path("plain")), "a file\n");
}

TEST_F(AtomicFileTest, MissingFolderIsAnIoError) {
  const Error error = CatchError([&] { WriteText(Path("no/such/out.csv"), "new\n"); });
  EXPECT_EQ(error.code(), ErrorCode::kIo);
  EXPECT_NE(error.message().find("No such file or directory"), std::string::npos) << error.what();
}

// The file size limit makes write() fail half-way like a full disk (EFBIG
// instead of ENOSPC), for root too. It is set in a child so the test
// process keeps its own limit.
TEST_F(AtomicFileTest, FailedWriteHalfWayKeepsTheOldFileByteForByte) {
  const std::string path = Path("out.csv");
  const std::string old_content = Content('o', 3000);
  WriteText(path, old_content);
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(pipe_fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG
    rlimit limit{};
    getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = 64 * 1024;
    setrlimit(RLIMIT_FSIZE, &limit);
    std::string report = "no error";
    try {
      WriteText(path, Content('n', 1 << 20));
    } catch (const Error& error) {
      report = std::string(ErrorCodeName(error.code())) + "|" + error.what();
    }
    const ssize_t written = write(pipe_fds[1], report.data(), report.size());
    _exit(written == static_cast<ssize_t>(report.size()) ? 0 : 1);
  }
  close(pipe_fds[1]);
  std::string report;
  char chunk[512];
  for (ssize_t n; (n = read(pipe_fds[0], chunk, sizeof(chunk))) > 0;) report.append(chunk, n);
  close(pipe_fds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(report.rfind(std::string(ErrorCodeName(ErrorCode::kIo)) + "|" + path, 0), 0u) << report;
  EXPECT_NE(report.find("File too large"), std::string::npos) << report;
  EXPECT_EQ(ReadAll(path), old_content);
  EXPECT_EQ(FolderEntries(dir_), std::vector<std::string>{"out.csv"});
}

TEST_F(AtomicFileTest, FileGroupReplacementPutsBackWhatAFailedSaveReplaced) {
  WriteText(Path("a.csv"), "old a\n");
  WriteText(Path("b.csv"), "old b\n");
  {
    FileGroupReplacement files;
    files.Keep(Path("a.csv"));
    WriteText(Path("a.csv"), "new a\n");
    files.Keep(Path("new.csv"));
    WriteText(Path("new.csv"), "created\n");
    files.Keep(Path("b.csv"));
    EXPECT_THROW(WriteText(Path("b.csv/x"), "fails\n"), Error);
  }  // no Commit(): the save failed
  EXPECT_EQ(ReadAll(Path("a.csv")), "old a\n");
  EXPECT_EQ(ReadAll(Path("b.csv")), "old b\n");
  EXPECT_EQ(FolderEntries(dir_), (std::vector<std::string>{"a.csv", "b.csv"}));

  {
    FileGroupReplacement files;
    files.Keep(Path("a.csv"));
    WriteText(Path("a.csv"), "new a\n");
    files.Commit();
  }
  EXPECT_EQ(ReadAll(Path("a.csv")), "new a\n");
  EXPECT_EQ(FolderEntries(dir_), (std::vector<std::string>{"a.csv", "b.csv"}));

  fs::create_directories(dir_ / "folder.csv");
  FileGroupReplacement files;
  const Error error = CatchError([&] { files.Keep(Path("folder.csv")); });
  EXPECT_EQ(error.code(), ErrorCode::kIo);
  EXPECT_NE(error.message().find("not a regular file"), std::string::npos) << error.what();
}

// A writer killed at random moments: the file is always the complete old or
// new content, never a mix or a truncation. Killed writes leave their
// temporary files (never read by anything), which the check ignores.
TEST_F(AtomicFileTest, RemovesWhatKilledSavesLeftBehind) {
  const std::string path = Path("tracks.csv");
  WriteText(path, "old");
  // The pid of a process that has ended.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  const std::string dead = std::to_string(child);
  const std::string alive = std::to_string(getppid());  // the test runner's parent lives
  const std::vector<std::string> stale = {path + ".tmp" + dead + "-0",
                                          path + ".keep" + dead + "-3"};
  const std::vector<std::string> kept = {path + ".tmp" + alive + "-1", path + ".tmp" + dead,
                                         path + ".tmpx-1", Path("other.csv.tmp" + dead + "-0")};
  for (const std::string& file : stale) WriteText(file, "half");
  for (const std::string& file : kept) WriteText(file, "half");
  WriteFileAtomically(path, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(ReadAll(path), "new");
  for (const std::string& file : stale) EXPECT_FALSE(std::filesystem::exists(file)) << file;
  for (const std::string& file : kept) EXPECT_TRUE(std::filesystem::exists(file)) << file;
}

TEST_F(AtomicFileTest, KilledWriterLeavesTheOldOrTheNewFile) {
  const std::string path = Path("big.csv");
  const size_t size = 4 << 20;
  const std::string contents[2] = {Content('a', size), Content('b', size)};
  // Kills fall within the first three writes, however fast this machine is.
  const auto start = std::chrono::steady_clock::now();
  WriteText(path, contents[0]);
  const auto write_us = std::chrono::duration_cast<std::chrono::microseconds>(
                            std::chrono::steady_clock::now() - start)
                            .count();
  std::mt19937 random(11);
  int max_delay_us = static_cast<int>(3 * write_us) + 1000;
  int saw[2] = {0, 0};
  // 20 rounds, then more with a longer window until both contents were seen:
  // on a loaded machine the child may not finish its first write in time.
  for (int round = 0; round < 80 && (round < 20 || saw[0] == 0 || saw[1] == 0); ++round) {
    if (round >= 20) max_delay_us = std::min(2 * max_delay_us, 4000000);
    std::uniform_int_distribution<int> delay_us(0, max_delay_us);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int k = 0;; ++k) WriteText(path, contents[(k + 1) % 2]);
    }
    usleep(static_cast<useconds_t>(delay_us(random)));
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::string now = ReadAll(path);
    const bool old_or_new = now == contents[0] || now == contents[1];
    ASSERT_TRUE(old_or_new) << "round " << round << ": " << now.size() << " bytes";
    ++saw[now == contents[1] ? 1 : 0];
  }
  // Both contents were seen: the kills did land during the writes.
  EXPECT_GT(saw[0], 0);
  EXPECT_GT(saw[1], 0);
}

}  // namespace
}  // namespace swarmtrack
