#include "isolation.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#if defined(__SANITIZE_THREAD__)
#define DEXPLAN_CHECKER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define DEXPLAN_CHECKER_TSAN 1
#endif
#endif

#ifdef DEXPLAN_CHECKER_TSAN
// Built with ThreadSanitizer: its first report ends the process with its exit status, so that a data race fails
// the check it happened in (a child ends with _exit, where a report alone would leave its exit status 0).
// TSAN_OPTIONS still overrides it.
extern "C" const char* __tsan_default_options() { return "halt_on_error=1"; }
#endif

namespace dexplan::conformance {

namespace {

#ifdef DEXPLAN_CHECKER_TSAN
constexpr int kSanitizerExitStatus = 66;  // ThreadSanitizer's exitcode
#else
constexpr int kSanitizerExitStatus = -1;
#endif

struct Isolation {
  bool enabled = true;
  double timeout_s = 60.0;
  int crashed = 0, timed_out = 0, ended = 0;
};
Isolation& State() {
  static Isolation state;
  return state;
}

std::string Seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

// Appends what is there to read; false at the end of the pipe (or an error other than an interruption).
bool ReadSome(int fd, std::string& out) {
  char buffer[8192];
  const ssize_t n = ::read(fd, buffer, sizeof(buffer));
  if (n > 0) {
    out.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
  return n < 0 && (errno == EINTR || errno == EAGAIN);
}

// --- the child's side of a check: its results, one record each, then an end mark ------------------------------
//
// A record is "P <type> <line> <file bytes> <message bytes>\n<file><message>"; the end mark is "E\n", written
// when the body returned (so a child that ends the process from inside the body is told from one that finished).

class PipeReporter : public testing::EmptyTestEventListener {
 public:
  explicit PipeReporter(int fd) : fd_(fd) {}
  void OnTestPartResult(const testing::TestPartResult& result) override {
    const std::string file = result.file_name() != nullptr ? result.file_name() : "";
    const std::string message = result.message() != nullptr ? result.message() : "";
    WriteAll(fd_, "P " + std::to_string(static_cast<int>(result.type())) + " " +
                      std::to_string(result.line_number()) + " " + std::to_string(file.size()) + " " +
                      std::to_string(message.size()) + "\n" + file + message);
  }

 private:
  int fd_;
};

void RunBodyInChild(const std::function<void()>& body, int fd) {
  // This process's copy of GoogleTest reports to the parent only; the parent prints (and writes any XML).
  testing::TestEventListeners& listeners = testing::UnitTest::GetInstance()->listeners();
  delete listeners.Release(listeners.default_result_printer());
  delete listeners.Release(listeners.default_xml_generator());
  listeners.Append(new PipeReporter(fd));
  try {
    body();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "C++ exception with description \"" << e.what() << "\" thrown in the test body.";
  } catch (...) {
    ADD_FAILURE() << "Unknown C++ exception thrown in the test body.";
  }
  WriteAll(fd, "E\n");
}

// Reports the child's results again, in this process; true when the child's end mark was there.
bool Relay(const std::string& records) {
  std::size_t at = 0;
  while (at < records.size()) {
    const std::size_t eol = records.find('\n', at);
    if (eol == std::string::npos) return false;
    const std::string header = records.substr(at, eol - at);
    at = eol + 1;
    if (header == "E") return true;
    int type = 0, line = 0;
    std::size_t file_size = 0, message_size = 0;
    if (std::sscanf(header.c_str(), "P %d %d %zu %zu", &type, &line, &file_size, &message_size) != 4 ||
        file_size + message_size > records.size() - at) {
      return false;
    }
    const std::string file = records.substr(at, file_size);
    const std::string message = records.substr(at + file_size, message_size);
    at += file_size + message_size;
    // As the child's own assertion recorded it: same type, place and message (GTEST_MESSAGE_AT_ does the same).
    testing::internal::AssertHelper(static_cast<testing::TestPartResult::Type>(type),
                                    file.empty() ? nullptr : file.c_str(), line, message.c_str()) = testing::Message();
  }
  return false;
}

}  // namespace

void SetIsolation(bool enabled, double timeout_s) {
  State().enabled = enabled;
  State().timeout_s = timeout_s;
}
bool IsolationEnabled() { return State().enabled; }
double IsolationTimeout() { return State().timeout_s; }

bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

ChildEnd RunInChild(const std::function<void(int fd)>& child, double timeout_s) {
  ChildEnd end;
  int fds[2];
  if (::pipe(fds) != 0) {
    end.how = ChildEnd::How::kNotStarted;
    end.output = std::string("cannot make a pipe: ") + std::strerror(errno);
    return end;
  }
  // Whatever is buffered would be written twice, once by each process.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    end.how = ChildEnd::How::kNotStarted;
    end.output = std::string("cannot start a child process: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return end;
  }
  if (pid == 0) {
    ::close(fds[0]);
    // A hanging child must not outlive a checker that is itself killed (by ctest's timeout, say).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    child(fds[1]);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(0);  // no atexit handlers, static destructors or sanitizer reports of the parent's state
  }
  ::close(fds[1]);
  int read_fd = fds[0];
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      end.how = ChildEnd::How::kTimedOut;
      break;
    }
    const auto left_ms = std::chrono::duration_cast<std::chrono::milliseconds>(left).count();
    if (read_fd >= 0) {
      pollfd p{read_fd, POLLIN, 0};
      const int wait_ms = static_cast<int>(std::max<long long>(1, std::min<long long>(100, left_ms)));
      if (::poll(&p, 1, wait_ms) > 0 && !ReadSome(read_fd, end.output)) {
        ::close(read_fd);
        read_fd = -1;
      }
    } else {
      // The pipe is closed: the child is ending (or a process it started holds the pipe no more).
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  if (read_fd >= 0) {
    // What the child wrote just before it ended.
    pollfd p{read_fd, POLLIN, 0};
    while (::poll(&p, 1, 0) > 0 && ReadSome(read_fd, end.output)) {
    }
    ::close(read_fd);
  }
  if (end.how != ChildEnd::How::kTimedOut) {
    if (WIFSIGNALED(status)) {
      end.how = ChildEnd::How::kSignaled;
      end.code = WTERMSIG(status);
    } else {
      end.how = ChildEnd::How::kExited;
      end.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
  }
  return end;
}

std::string SignalName(int signal) {
  struct Named {
    int number;
    const char* name;
  };
  static const Named kNames[] = {
      {SIGSEGV, "SIGSEGV"}, {SIGBUS, "SIGBUS"},   {SIGABRT, "SIGABRT"}, {SIGFPE, "SIGFPE"},   {SIGILL, "SIGILL"},
      {SIGKILL, "SIGKILL"}, {SIGTERM, "SIGTERM"}, {SIGTRAP, "SIGTRAP"}, {SIGSYS, "SIGSYS"},   {SIGPIPE, "SIGPIPE"},
      {SIGINT, "SIGINT"},   {SIGQUIT, "SIGQUIT"}, {SIGHUP, "SIGHUP"},   {SIGALRM, "SIGALRM"}, {SIGUSR1, "SIGUSR1"},
      {SIGUSR2, "SIGUSR2"}, {SIGXCPU, "SIGXCPU"}, {SIGXFSZ, "SIGXFSZ"},
  };
  for (const Named& n : kNames) {
    if (n.number == signal) return n.name;
  }
  return "signal " + std::to_string(signal);
}

std::string DescribeEnd(const ChildEnd& end, double timeout_s) {
  switch (end.how) {
    case ChildEnd::How::kSignaled: return "crashed with " + SignalName(end.code);
    case ChildEnd::How::kTimedOut: return "did not return within " + Seconds(timeout_s);
    case ChildEnd::How::kNotStarted: return "could not be run (" + end.output + ")";
    case ChildEnd::How::kExited: break;
  }
  if (end.code == kSanitizerExitStatus) {
    return "was ended by ThreadSanitizer (exit status " + std::to_string(end.code) + ") at its report above";
  }
  return "ended its process with exit status " + std::to_string(end.code);
}

void RunCheck(const std::function<void()>& body) {
  Isolation& state = State();
  if (!state.enabled) {
    body();
    return;
  }
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = std::string(info->test_suite_name()) + "." + info->name();
  const ChildEnd end = RunInChild([&](int fd) { RunBodyInChild(body, fd); }, state.timeout_s);
  const bool finished = Relay(end.output);
  if (end.Normal() && finished) return;
  // A child that ended with status 0 without its end mark left from inside the body (exit(0) in a plugin).
  const std::string how = end.Normal() ? "ended its process (exit status 0) before the check finished"
                                       : DescribeEnd(end, state.timeout_s);
  switch (end.how) {
    case ChildEnd::How::kSignaled: ++state.crashed; break;
    case ChildEnd::How::kTimedOut: ++state.timed_out; break;
    case ChildEnd::How::kExited: ++state.ended; break;
    case ChildEnd::How::kNotStarted: break;
  }
  const bool ended = end.how == ChildEnd::How::kExited && end.code != kSanitizerExitStatus;
  ADD_FAILURE() << how << " in " << test
                << (end.how == ChildEnd::How::kTimedOut ? " (the limit is --test-timeout): every call into a plugin "
                                                          "must return, and the planner makes thousands of them"
                    : ended ? ": a plugin must report problems as dexplan errors, never end the process"
                            : "");
}

std::string IsolationSummary() {
  const Isolation& state = State();
  std::string parts;
  auto add = [&](int n, const std::string& words) {
    if (n == 0) return;
    parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " check" + (n == 1 ? " " : "s ") + words;
  };
  add(state.crashed, "crashed");
  add(state.timed_out, "did not return within " + Seconds(state.timeout_s));
  add(state.ended, "ended the process");
  return parts;
}

}  // namespace dexplan::conformance
