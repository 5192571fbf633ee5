#include "dexplan/config/config_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "dexplan/sdk/errors.h"

#include <Eigen/Eigenvalues>

namespace dexplan {

std::string ExpandHome(const std::string& path) {
  if (path.empty() || path[0] != '~' || (path.size() > 1 && path[1] != '/')) return path;
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return path;
  return std::string(home) + path.substr(1);
}

MapReader::MapReader(const Config& node, std::string context, std::vector<std::string> keys)
    : node_(node), context_(std::move(context)), keys_(std::move(keys)) {
  if (node_.IsNull()) {
    empty_ = Config::Map({}, node_.location());
    return;
  }
  if (!node_.IsMap()) {
    throw ConfigError(node_.location(), context_ + " must be a map with keys " + JoinNames(keys_) + ", got " +
                                            node_.TypeName() + (node_.IsList() ? "" : " " + node_.ToString()));
  }
  for (const auto& [key, value] : node_.Entries()) {
    (void)value;
    if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) continue;
    const std::string near = SuggestNearest(key, keys_);
    throw ConfigError(node_.KeyLocation(key), "unknown key '" + key + "' in " + context_ +
                                                  (near.empty() ? "." : "; did you mean '" + near + "'?") +
                                                  " Valid keys: " + JoinNames(keys_));
  }
}

void MapReader::CheckDeclared(const std::string& key) const {
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
    throw ContractError("MapReader: key '" + key + "' of " + context_ + " read but not declared");
  }
}

bool MapReader::Has(const std::string& key) const { return Optional(key) != nullptr; }

const Config* MapReader::Optional(const std::string& key) const {
  CheckDeclared(key);
  const Config& map = node_.IsNull() ? empty_ : node_;
  const Config* v = map.Find(key);
  return v != nullptr && !v->IsNull() ? v : nullptr;
}

const Config& MapReader::Required(const std::string& key) const {
  const Config* v = Optional(key);
  if (v == nullptr) throw ConfigError(location(), "missing required key '" + key + "' in " + context_);
  return *v;
}

std::string MapReader::OneOf(const std::vector<std::string>& keys) const {
  std::vector<std::string> present;
  for (const auto& k : keys) {
    if (Has(k)) present.push_back(k);
  }
  if (present.size() == 1) return present.front();
  if (present.empty()) {
    throw ConfigError(location(), context_ + " needs one of: " + JoinNames(keys));
  }
  throw ConfigError(node_.KeyLocation(present[1]),
                    context_ + " takes only one of " + JoinNames(keys) + ", got both '" + present[0] + "' and '" +
                        present[1] + "'");
}

Config MapReader::Check(const std::string& key, const Parameter& p) const {
  Config checked = p.Check(Required(key), context_);
  CheckMagnitude(checked, "'" + key + "' in " + context_);
  return checked;
}

void CheckMagnitude(const Config& checked, const std::string& what) {
  if (checked.IsList()) {
    const auto& items = checked.AsList();
    for (std::size_t i = 0; i < items.size(); ++i) CheckMagnitude(items[i], what + "[" + std::to_string(i) + "]");
    return;
  }
  if (checked.IsMap()) {
    for (const auto& [key, value] : checked.Entries()) CheckMagnitude(value, what + "." + key);
    return;
  }
  if (checked.type() != Config::Type::kDouble) return;
  const double v = checked.AsDouble();
  CheckMagnitude(v, checked.location(), what + " = " + NumberText(v));
}

void CheckMagnitude(double v, const SourceLocation& where, const std::string& what) {
  if (std::abs(v) > kMaxTaskNumber) {
    throw ConfigError(where, what + " is too large: numbers in a task file are at most " + NumberText(kMaxTaskNumber) +
                                 " in magnitude");
  }
}

namespace {
Parameter Param(const std::string& key, ParameterType type, double lo, double hi, int size = -1) {
  Parameter p;
  p.name = key;
  p.type = type;
  p.minimum = lo;
  p.maximum = hi;
  p.size = size;
  return p;
}
}  // namespace

double MapReader::Number(const std::string& key, double default_value, double lo, double hi) const {
  if (!Has(key)) return default_value;
  return RequiredNumber(key, lo, hi);
}

double MapReader::RequiredNumber(const std::string& key, double lo, double hi) const {
  return Check(key, Param(key, ParameterType::kDouble, lo, hi)).AsDouble();
}

std::int64_t MapReader::Integer(const std::string& key, std::int64_t default_value, double lo, double hi) const {
  if (!Has(key)) return default_value;
  return Check(key, Param(key, ParameterType::kInt, lo, hi)).AsInt();
}

bool MapReader::Bool(const std::string& key, bool default_value) const {
  if (!Has(key)) return default_value;
  return Check(key, Param(key, ParameterType::kBool, -kInf, kInf)).AsBool();
}

std::string MapReader::String(const std::string& key, const std::string& default_value,
                              const std::vector<std::string>& choices) const {
  if (!Has(key)) return default_value;
  return RequiredString(key, choices);
}

std::string MapReader::RequiredString(const std::string& key, const std::vector<std::string>& choices) const {
  Parameter p = Param(key, ParameterType::kString, -kInf, kInf);
  p.choices = choices;
  return Check(key, p).AsString();
}

Eigen::VectorXd MapReader::Vector(const std::string& key, const Eigen::VectorXd& default_value, int size, double lo,
                                  double hi) const {
  if (!Has(key)) return default_value;
  return RequiredVector(key, size, lo, hi);
}

Eigen::VectorXd MapReader::RequiredVector(const std::string& key, int size, double lo, double hi) const {
  return Check(key, Param(key, ParameterType::kVector, lo, hi, size)).AsVector();
}

std::vector<Eigen::VectorXd> MapReader::VectorList(const std::string& key, int size) const {
  if (!Has(key)) return {};
  return Check(key, Param(key, ParameterType::kVectorList, -kInf, kInf, size)).AsVectorList();
}

std::vector<std::string> MapReader::StringList(const std::string& key) const {
  if (!Has(key)) return {};
  return Check(key, Param(key, ParameterType::kStringList, -kInf, kInf)).AsStringList();
}

Pose PoseFromVector(const Eigen::VectorXd& v, const SourceLocation& where, const std::string& key) {
  const double norm = v.tail<4>().norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    throw ConfigError(where, "'" + key + "' is [x, y, z, qx, qy, qz, qw]; its quaternion has norm " +
                                 NumberText(norm) + ", it must be a unit quaternion (within 1e-3)");
  }
  return Pose::FromVector(v);
}

void CheckSpatialInertia(const Matrix6& m, const SourceLocation& where, const std::string& what) {
  if (!m.allFinite()) throw ConfigError(where, what + " must hold finite numbers");
  if (!m.isApprox(m.transpose(), 1e-9)) throw ConfigError(where, what + " must be symmetric");
  Eigen::SelfAdjointEigenSolver<Matrix6> eig(m);
  if (eig.eigenvalues().minCoeff() <= 0.0) throw ConfigError(where, what + " must be positive definite");
}

}  // namespace dexplan
