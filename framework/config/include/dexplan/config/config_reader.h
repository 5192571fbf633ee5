#pragma once
/// @file
/// Strict reading of one map of a task file: every key must be one of the declared keys (an unknown key is an
/// error naming the nearest valid one), and typed reads check types and ranges with the SDK's parameter checks, so
/// task files and plugin configs report problems in one format: file:line:column: what is wrong.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/types.h"

namespace dexplan {

/// A path as a shell would read it: a leading "~" or "~/" is the home folder ($HOME); anything else is returned as
/// it is (relative paths stay relative). "~user/..." is not expanded.
std::string ExpandHome(const std::string& path);

/// The largest magnitude of a number in a task file (beyond the ranges of each key): lengths, masses, forces and
/// their products stay far from overflow.
constexpr double kMaxTaskNumber = 1e9;

/// Throws ConfigError (at the value) when a number of `checked` (a value already checked against its parameter: a
/// number, or a list of them, or a list of lists) is larger in magnitude than kMaxTaskNumber. Integers are left
/// to their parameters' ranges. `what` names the value, e.g. "'weight' in physics".
void CheckMagnitude(const Config& checked, const std::string& what);

/// Throws ConfigError at `where` when |v| > kMaxTaskNumber. `what` names the value and shows it ("'mass' = 1e12").
void CheckMagnitude(double v, const SourceLocation& where, const std::string& what);

/// The pose [x, y, z, qx, qy, qz, qw] that `v` (7 numbers, already finite and in range) holds for the key `key`
/// read at `where`. @throws ConfigError at `where` unless the quaternion has norm 1 within 1e-3.
Pose PoseFromVector(const Eigen::VectorXd& v, const SourceLocation& where, const std::string& key);

/// Throws ConfigError at `where` unless m (a 6x6 spatial inertia) is finite, symmetric and positive definite.
void CheckSpatialInertia(const Matrix6& m, const SourceLocation& where, const std::string& what);

/// Reads one map. Every typed read checks the value against its type and range (with the SDK's Parameter::Check,
/// which also rejects infinity and NaN) and against kMaxTaskNumber.
class MapReader {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  /// @param node a map, or null (read as an empty map)
  /// @param context what the map is, for messages, e.g. "'physics'"
  /// @param keys every valid key of this map
  /// @throws ConfigError when node is not a map or has a key not in `keys`
  MapReader(const Config& node, std::string context, std::vector<std::string> keys);

  bool Has(const std::string& key) const;
  /// The value, or throws ConfigError "missing required key".
  const Config& Required(const std::string& key) const;
  /// The value or nullptr.
  const Config* Optional(const std::string& key) const;
  const SourceLocation& location() const { return node_.location(); }
  const std::string& context() const { return context_; }
  /// Exactly one of `keys` must be present; returns it. @throws ConfigError when none or several are.
  std::string OneOf(const std::vector<std::string>& keys) const;

  double Number(const std::string& key, double default_value, double lo = -kInf, double hi = kInf) const;
  double RequiredNumber(const std::string& key, double lo = -kInf, double hi = kInf) const;
  std::int64_t Integer(const std::string& key, std::int64_t default_value, double lo = -kInf, double hi = kInf) const;
  bool Bool(const std::string& key, bool default_value) const;
  std::string String(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& choices = {}) const;
  std::string RequiredString(const std::string& key, const std::vector<std::string>& choices = {}) const;
  /// A list of numbers of length `size` (-1: any), each in [lo, hi].
  Eigen::VectorXd Vector(const std::string& key, const Eigen::VectorXd& default_value, int size, double lo = -kInf,
                         double hi = kInf) const;
  Eigen::VectorXd RequiredVector(const std::string& key, int size, double lo = -kInf, double hi = kInf) const;
  std::vector<Eigen::VectorXd> VectorList(const std::string& key, int size) const;
  std::vector<std::string> StringList(const std::string& key) const;

 private:
  void CheckDeclared(const std::string& key) const;
  Config Check(const std::string& key, const Parameter& p) const;

  const Config& node_;
  Config empty_;
  std::string context_;
  std::vector<std::string> keys_;
};

}  // namespace dexplan
