#pragma once
/// @file
/// What every conformance tier uses to register its tests, to create the plugin it checks, to judge what a plugin
/// throws and to word and collect its failures (defined in tier_support.cc).

#include <exception>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin_library.h"
#include "dexplan/sdk/types.h"

namespace dexplan::conformance {

/// Registers the GoogleTest test suite.name running `body` (in a child process of its own when isolation is on,
/// see isolation.h).
void Register(const std::string& suite, const std::string& name, std::function<void()> body);

/// The config every tier configures the plugins it checks with (through Configured): null (every default) unless
/// `--config FILE` gave one; `description` says which in messages ("defaults", "the config in my.yaml").
void SetCheckedConfig(Config config, std::string description);
const Config& CheckedConfig();
const std::string& CheckedConfigDescription();

/// Runs f and reports (with `what`) what escaped it that a plugin must never let out: a non-dexplan exception it
/// let escape (kPluginFailure), a foreign or a non-standard exception. Any other dexplan error is passed to
/// `on_error`. True when f returned.
bool RunGuarded(const std::function<void()>& f, const std::string& what,
                const std::function<void(const Error&)>& on_error);

/// f must throw a dexplan error of one of `kinds`; a foreign exception, another kind or no exception is a failure
/// (reported with `what`).
void ExpectError(const std::function<void()>& f, std::initializer_list<ErrorKind> kinds, const std::string& what);

/// f must not throw; a dexplan error is reported with its message, anything else as an escape.
void ExpectNoError(const std::function<void()>& f, const std::string& what);

/// The plugin `id` of `library` as a T, created and configured with CheckedConfig(); nullptr (after a reported
/// failure) when that fails.
template <class T>
PluginPtr<T> Configured(const std::shared_ptr<const PluginLibrary>& library, const std::string& id) {
  PluginPtr<T> plugin;
  bool ok = false;
  ExpectNoError(
      [&] {
        plugin = library->CreateAs<T>(id);
        plugin->Configure(CheckedConfig());
        ok = true;
      },
      "creating '" + id + "' and configuring it with " + CheckedConfigDescription());
  if (!ok) plugin.reset();
  return plugin;
}

// --- values in messages ---------------------------------------------------------------------------------------

/// A number with 9 significant digits.
std::string Fmt(double v);
/// A vector of any size with 17 significant digits (every bit of a double): [a, b, ...].
std::string Fmt(const Eigen::VectorXd& v);
/// A point or direction with `digits` significant digits: (x, y, z).
std::string Fmt(const Vector3& v, int digits = 9);
/// A pose [x y z qx qy qz qw] with 9 significant digits.
std::string PoseText(const Pose& pose);

// --- answers compared as text (the threads tier): every bit of every number (17 significant digits) -----------

std::string Exact(double v);
std::string Exact(const std::vector<double>& values);
std::string Exact(const Vector3& v);
std::string Exact(const std::vector<Vector3>& points);
std::string Exact(const Pose& pose);
std::string Exact(const ContactPoint& contact);
/// One contact per finger, "-" for an inactive one.
std::string Exact(const RobotContacts& contacts);

// --- collecting failures --------------------------------------------------------------------------------------

/// Reports the first few failures of one check one by one and counts the rest.
class Failures {
 public:
  /// Failures reported one by one; the rest are counted.
  static constexpr int kMaxReported = 5;

  explicit Failures(std::string check) : check_(std::move(check)) {}
  Failures(const Failures&) = delete;
  Failures& operator=(const Failures&) = delete;
  ~Failures();
  void Add(const std::string& message);
  int count() const { return count_; }

 private:
  std::string check_;
  int count_ = 0;
};

/// Runs f; a thrown error is added to `failures` with `what` (and false returned).
template <class F>
bool Try(Failures& failures, const std::string& what, F&& f) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    failures.Add(what + " threw a " + std::string(ErrorKindName(e.kind())) + ": " + e.what());
  } catch (const std::exception& e) {
    failures.Add(what + ": a non-dexplan exception escaped: " + e.what());
  } catch (...) {
    failures.Add(what + ": a non-standard exception escaped");
  }
  return false;
}

}  // namespace dexplan::conformance
