#pragma once
// Helpers of the tests that run the `dexplan` binary as a user does: a command's exit status and output, and a
// fresh folder per test.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace dexplan_test {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;     // the exit status; -1 when the command did not exit normally
  std::string output;  // stdout and stderr
  double seconds = 0;  // wall clock
};

// Runs a shell command, with its stderr folded into its stdout.
inline CommandResult RunShell(const std::string& command) {
  CommandResult r;
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef DEXPLAN_EXE
inline CommandResult Dexplan(const std::string& args) { return RunShell(std::string(DEXPLAN_EXE) + " " + args); }
#endif

inline std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// A fresh folder per test, named after it, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "dexplan_test_") {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    path_ = fs::temp_directory_path() / (prefix + std::to_string(getpid()) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace dexplan_test
