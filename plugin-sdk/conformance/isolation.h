#pragma once
/// @file
/// Running each check of dexplan-plugin-check in a child process of its own, with a time limit, so that a plugin
/// that crashes or hangs fails the check it was in ("crashed with SIGSEGV in Mechanics/x.Case_y", "did not return
/// within 60 s in ...") and the other checks still run.
///
/// The parent stays the GoogleTest program: it filters, orders, prints and sums up the tests as usual. Each test's
/// body forks; the child runs the body with GoogleTest's printers removed and sends every result (failure, skip)
/// through a pipe; the parent reports them again as its own, as if the body had run in it, then how the child
/// ended when that was abnormal.

#include <functional>
#include <string>

namespace dexplan::conformance {

/// Whether checks run in child processes (the default), and the time limit of each.
void SetIsolation(bool enabled, double timeout_s);
bool IsolationEnabled();
double IsolationTimeout();

/// Runs the body of the current GoogleTest test: in a child process when isolation is on, else here.
void RunCheck(const std::function<void()>& body);

/// How a child process ended, and what it wrote to its pipe.
struct ChildEnd {
  enum class How { kExited, kSignaled, kTimedOut, kNotStarted } how = How::kExited;
  int code = 0;        ///< the exit status (kExited) or the signal (kSignaled)
  std::string output;  ///< what the child wrote to the pipe it was given; the reason for kNotStarted
  bool Normal() const { return how == How::kExited && code == 0; }
};

/// Forks, runs `child(fd)` in the child (fd is the write end of a pipe to this process) and ends the child with
/// status 0 when it returns; waits at most `timeout_s`, then kills it (SIGKILL). The child also dies with this
/// process.
ChildEnd RunInChild(const std::function<void(int fd)>& child, double timeout_s);

/// Writes all of `text` to `fd` (retrying short writes); false when the pipe is gone.
bool WriteAll(int fd, const std::string& text);

/// "SIGSEGV", "SIGBUS", ... or "signal 42".
std::string SignalName(int signal);

/// Words for an end that is not Normal(): "crashed with SIGSEGV", "did not return within 60 s", "ended its
/// process with exit status 3".
std::string DescribeEnd(const ChildEnd& end, double timeout_s);

/// How many checks ended abnormally so far, for the closing summary ("" when none did).
std::string IsolationSummary();

}  // namespace dexplan::conformance
