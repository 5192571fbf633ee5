// The replay program of a fuzz target, for builds without libFuzzer: runs LLVMFuzzerTestOneInput over every file
// of the folders (or the files) given, in sorted order, skipping names that start with '.'.
//
//   fuzz_replay_<target> [--pending] PATH...
//
// Plain mode runs every input in this process: a crash or a sanitizer report fails the run, and the input is named
// on stderr before it runs. --pending runs each input in a child process of its own with a time limit and reports
// which still fail: inputs of findings not fixed yet (tests/fuzz/pending/<target>/); it exits 77 (ctest: skipped)
// while any still fails, 0 when all pass (then move them to regressions/).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "fuzz_support.h"

namespace fs = std::filesystem;

namespace {

constexpr int kSkipped = 77;
constexpr unsigned kPendingTimeLimitS = 60;

std::vector<std::uint8_t> ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
    std::exit(2);
  }
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void Run(const std::vector<std::uint8_t>& bytes) {
  // A copy of exactly the input's size, so that a read past its end is a sanitizer report, as under libFuzzer.
  std::unique_ptr<std::uint8_t[]> copy(new std::uint8_t[std::max<std::size_t>(bytes.size(), 1)]);
  std::copy(bytes.begin(), bytes.end(), copy.get());
  LLVMFuzzerTestOneInput(copy.get(), bytes.size());
}

// "exit status N", "killed by SIGSEGV" or "did not return within N s".
std::string RunInChild(const std::vector<std::uint8_t>& bytes) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("replay: fork");
    std::exit(2);
  }
  if (pid == 0) {
    alarm(kPendingTimeLimitS);
    Run(bytes);
    std::fflush(nullptr);
    _exit(0);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::perror("replay: waitpid");
      std::exit(2);
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status) == 0 ? "" : "exit status " + std::to_string(WEXITSTATUS(status));
  if (WTERMSIG(status) == SIGALRM) return "did not return within " + std::to_string(kPendingTimeLimitS) + " s";
  const char* name = sigabbrev_np(WTERMSIG(status));
  return name != nullptr ? std::string("killed by SIG") + name : "killed by signal " + std::to_string(WTERMSIG(status));
}

}  // namespace

int main(int argc, char** argv) {
  bool pending = false;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--pending") {
      pending = true;
      continue;
    }
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> inside;
      for (const auto& entry : fs::directory_iterator(arg)) {
        if (entry.is_regular_file() && entry.path().filename().string().front() != '.') inside.push_back(entry.path());
      }
      std::sort(inside.begin(), inside.end());
      files.insert(files.end(), inside.begin(), inside.end());
    } else if (fs::is_regular_file(arg, ec)) {
      files.emplace_back(arg);
    } else {
      std::fprintf(stderr, "replay: %s is neither a folder nor a file\n", arg.c_str());
      return 2;
    }
  }
  if (files.empty() && !pending) {
    std::fprintf(stderr, "replay: no inputs; give folders of inputs (a corpus, regressions)\n");
    return 2;
  }
  std::vector<std::string> failing;
  for (const fs::path& file : files) {
    const std::vector<std::uint8_t> bytes = ReadBytes(file);
    if (!pending) {
      std::fprintf(stderr, "replay: %s\n", file.c_str());
      Run(bytes);
      continue;
    }
    const std::string outcome = RunInChild(bytes);
    std::printf("%s: %s\n", file.c_str(), outcome.empty() ? "passes now (move it to regressions/)" : outcome.c_str());
    if (!outcome.empty()) failing.push_back(file.string());
  }
  if (pending) {
    std::printf("%zu pending input%s, %zu still failing\n", files.size(), files.size() == 1 ? "" : "s", failing.size());
    return failing.empty() ? 0 : kSkipped;
  }
  std::printf("replayed %zu input%s without a finding\n", files.size(), files.size() == 1 ? "" : "s");
  return 0;
}
