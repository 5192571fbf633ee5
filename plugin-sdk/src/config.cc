#include "dexplan/sdk/config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "dexplan/sdk/plugin.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

namespace {
std::string FormatNumber(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  // Keep a marker that this is a floating-point value.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Quote(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

std::string FormatBound(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = FormatNumber(v);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}
}  // namespace

Config Config::Bool(bool value, SourceLocation where) {
  Config c;
  c.type_ = Type::kBool;
  c.bool_ = value;
  c.location_ = std::move(where);
  return c;
}
Config Config::Int(std::int64_t value, SourceLocation where) {
  Config c;
  c.type_ = Type::kInt;
  c.int_ = value;
  c.location_ = std::move(where);
  return c;
}
Config Config::Double(double value, SourceLocation where) {
  Config c;
  c.type_ = Type::kDouble;
  c.double_ = value;
  c.location_ = std::move(where);
  return c;
}
Config Config::String(std::string value, SourceLocation where) {
  Config c;
  c.type_ = Type::kString;
  c.string_ = std::move(value);
  c.location_ = std::move(where);
  return c;
}
Config Config::List(std::vector<Config> items, SourceLocation where) {
  Config c;
  c.type_ = Type::kList;
  c.list_ = std::move(items);
  c.location_ = std::move(where);
  return c;
}
Config Config::Map(std::vector<Entry> entries, SourceLocation where) {
  Config c;
  c.type_ = Type::kMap;
  c.location_ = std::move(where);
  for (auto& [key, value] : entries) c.Set(key, std::move(value));
  return c;
}
Config Config::Vector(const Eigen::VectorXd& values, SourceLocation where) {
  std::vector<Config> items;
  for (Eigen::Index i = 0; i < values.size(); ++i) items.push_back(Double(values[i], where));
  return List(std::move(items), std::move(where));
}
Config Config::VectorList(const std::vector<Eigen::VectorXd>& values, SourceLocation where) {
  std::vector<Config> items;
  for (const auto& v : values) items.push_back(Vector(v, where));
  return List(std::move(items), std::move(where));
}
Config Config::StringList(const std::vector<std::string>& values, SourceLocation where) {
  std::vector<Config> items;
  for (const auto& v : values) items.push_back(String(v, where));
  return List(std::move(items), std::move(where));
}

const char* Config::TypeName(Type type) {
  switch (type) {
    case Type::kNull: return "null";
    case Type::kBool: return "bool";
    case Type::kInt: return "integer";
    case Type::kDouble: return "number";
    case Type::kString: return "string";
    case Type::kList: return "list";
    case Type::kMap: return "map";
  }
  return "?";
}
const char* Config::TypeName() const { return TypeName(type_); }

void Config::ThrowWrongType(const char* wanted) const {
  throw ConfigError(location_, std::string("expected ") + wanted + ", got " + TypeName() +
                                   (IsList() || IsMap() ? "" : " " + ToString()));
}

bool Config::AsBool() const {
  if (!IsBool()) ThrowWrongType("a bool (true or false)");
  return bool_;
}
std::int64_t Config::AsInt() const {
  if (!IsInt()) ThrowWrongType("an integer");
  return int_;
}
double Config::AsDouble() const {
  if (type_ == Type::kInt) return static_cast<double>(int_);
  if (type_ != Type::kDouble) ThrowWrongType("a number");
  return double_;
}
const std::string& Config::AsString() const {
  if (!IsString()) ThrowWrongType("a string");
  return string_;
}
const std::vector<Config>& Config::AsList() const {
  if (!IsList()) ThrowWrongType("a list");
  return list_;
}
Eigen::VectorXd Config::AsVector() const {
  const auto& items = AsList();
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].IsNumber()) items[i].ThrowWrongType("a number (in a list of numbers)");
    v[static_cast<Eigen::Index>(i)] = items[i].AsDouble();
  }
  return v;
}
std::vector<Eigen::VectorXd> Config::AsVectorList() const {
  std::vector<Eigen::VectorXd> out;
  for (const auto& item : AsList()) out.push_back(item.AsVector());
  return out;
}
std::vector<std::string> Config::AsStringList() const {
  std::vector<std::string> out;
  for (const auto& item : AsList()) out.push_back(item.AsString());
  return out;
}

const std::vector<Config::Entry>& Config::Entries() const {
  if (!IsMap()) ThrowWrongType("a map");
  return map_;
}
std::vector<std::string> Config::Keys() const {
  std::vector<std::string> keys;
  for (const auto& e : Entries()) keys.push_back(e.first);
  return keys;
}
const Config* Config::Find(const std::string& key) const {
  for (const auto& e : Entries()) {
    if (e.first == key) return &e.second;
  }
  return nullptr;
}
const Config& Config::At(const std::string& key) const {
  const Config* c = Find(key);
  if (c == nullptr) {
    throw ConfigError(location_, "missing key '" + key + "' (keys here: " + JoinNames(Keys()) + ")");
  }
  return *c;
}
void Config::Set(const std::string& key, Config value, SourceLocation key_location) {
  if (IsNull()) type_ = Type::kMap;
  if (!IsMap()) ThrowWrongType("a map");
  if (!key_location.IsKnown()) key_location = value.location();
  key_locations_.resize(map_.size());
  for (std::size_t i = 0; i < map_.size(); ++i) {
    if (map_[i].first == key) {
      map_[i].second = std::move(value);
      key_locations_[i] = std::move(key_location);
      return;
    }
  }
  map_.emplace_back(key, std::move(value));
  key_locations_.push_back(std::move(key_location));
}
SourceLocation Config::KeyLocation(const std::string& key) const {
  const auto& entries = Entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].first == key) {
      if (i < key_locations_.size() && key_locations_[i].IsKnown()) return key_locations_[i];
      return entries[i].second.location();
    }
  }
  return location_;
}
void Config::Append(Config value) {
  if (IsNull()) type_ = Type::kList;
  if (!IsList()) ThrowWrongType("a list");
  list_.push_back(std::move(value));
}
std::size_t Config::size() const {
  if (IsList()) return list_.size();
  if (IsMap()) return map_.size();
  return 0;
}

std::string Config::ToString() const {
  switch (type_) {
    case Type::kNull: return "null";
    case Type::kBool: return bool_ ? "true" : "false";
    case Type::kInt: return std::to_string(int_);
    case Type::kDouble: return FormatNumber(double_);
    case Type::kString: return Quote(string_);
    case Type::kList: {
      std::string s = "[";
      for (std::size_t i = 0; i < list_.size(); ++i) s += (i ? ", " : "") + list_[i].ToString();
      return s + "]";
    }
    case Type::kMap: {
      std::string s = "{";
      for (std::size_t i = 0; i < map_.size(); ++i) s += (i ? ", " : "") + map_[i].first + ": " + map_[i].second.ToString();
      return s + "}";
    }
  }
  return "?";
}

bool Config::operator==(const Config& o) const {
  if (IsNumber() && o.IsNumber() && (type_ == Type::kDouble || o.type_ == Type::kDouble)) {
    return AsDouble() == o.AsDouble();
  }
  if (type_ != o.type_) return false;
  switch (type_) {
    case Type::kNull: return true;
    case Type::kBool: return bool_ == o.bool_;
    case Type::kInt: return int_ == o.int_;
    case Type::kDouble: return double_ == o.double_;
    case Type::kString: return string_ == o.string_;
    case Type::kList: return list_ == o.list_;
    case Type::kMap: return map_ == o.map_;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------------------------

const char* ParameterTypeName(ParameterType type) {
  switch (type) {
    case ParameterType::kBool: return "bool";
    case ParameterType::kInt: return "int";
    case ParameterType::kDouble: return "double";
    case ParameterType::kString: return "string";
    case ParameterType::kVector: return "vector";
    case ParameterType::kVectorList: return "vector list";
    case ParameterType::kStringList: return "string list";
    case ParameterType::kMapList: return "map list";
  }
  return "?";
}

namespace {
bool HasRange(const Parameter& p) { return !std::isinf(p.minimum) || !std::isinf(p.maximum); }

std::string RangeText(const Parameter& p) {
  return std::string(std::isinf(p.minimum) ? "(" : "[") + FormatBound(p.minimum) + ", " + FormatBound(p.maximum) +
         (std::isinf(p.maximum) ? ")" : "]");
}

std::string UnitSuffix(const Parameter& p) {
  return p.unit.empty() || p.unit == "1" ? "" : " " + p.unit;
}

void CheckNumber(const Parameter& p, const Config& value, double v, const std::string& what) {
  // Whatever the range, a value is a finite number: infinity and NaN would reach the plugin's arithmetic.
  if (!std::isfinite(v)) {
    throw ConfigError(value.location(), what + " = " + FormatBound(v) + " is not a finite number: it must be in " +
                                            RangeText(p) + UnitSuffix(p) + ", written as a number");
  }
  if (v < p.minimum || v > p.maximum) {
    throw ConfigError(value.location(), what + " = " + FormatBound(v) + " is out of range: it must be in " +
                                            RangeText(p) + UnitSuffix(p));
  }
}

void CheckSize(const Parameter& p, const Config& value, std::size_t n, const std::string& what) {
  if (p.size >= 0 && n != static_cast<std::size_t>(p.size)) {
    throw ConfigError(value.location(), what + " must have " + std::to_string(p.size) + " numbers, got " +
                                            std::to_string(n));
  }
}

Config CheckVector(const Parameter& p, const Config& value, const std::string& what) {
  if (!value.IsList()) {
    throw ConfigError(value.location(), what + " must be a list of numbers, got " + value.TypeName());
  }
  std::vector<Config> items;
  for (std::size_t i = 0; i < value.AsList().size(); ++i) {
    const Config& item = value.AsList()[i];
    const std::string item_name = what + "[" + std::to_string(i) + "]";
    if (!item.IsNumber()) {
      throw ConfigError(item.location(), item_name + " must be a number, got " + item.TypeName() +
                                             (item.IsList() || item.IsMap() ? "" : " " + item.ToString()));
    }
    CheckNumber(p, item, item.AsDouble(), item_name);
    items.push_back(Config::Double(item.AsDouble(), item.location()));
  }
  CheckSize(p, value, items.size(), what);
  return Config::List(std::move(items), value.location());
}
}  // namespace

Config Parameter::Check(const Config& value, const std::string& context) const {
  const std::string what = "'" + name + "'" + (context.empty() ? "" : " in " + context);
  auto wrong = [&](const char* expected) -> ConfigError {
    return ConfigError(value.location(), what + " must be " + expected + ", got " + value.TypeName() +
                                             (value.IsList() || value.IsMap() ? "" : " " + value.ToString()));
  };
  switch (type) {
    case ParameterType::kBool:
      if (!value.IsBool()) throw wrong("true or false");
      return value;
    case ParameterType::kInt:
      if (!value.IsInt()) throw wrong("an integer");
      CheckNumber(*this, value, static_cast<double>(value.AsInt()), what);
      return value;
    case ParameterType::kDouble:
      if (!value.IsNumber()) throw wrong("a number");
      CheckNumber(*this, value, value.AsDouble(), what);
      return Config::Double(value.AsDouble(), value.location());
    case ParameterType::kString:
      if (!value.IsString()) throw wrong("a string");
      if (!choices.empty() &&
          std::find(choices.begin(), choices.end(), value.AsString()) == choices.end()) {
        const std::string near = SuggestNearest(value.AsString(), choices);
        throw ConfigError(value.location(), what + " = " + value.ToString() + " is not one of " +
                                                JoinNames(choices) + (near.empty() ? "" : "; did you mean '" + near + "'?"));
      }
      return value;
    case ParameterType::kVector:
      return CheckVector(*this, value, what);
    case ParameterType::kVectorList: {
      if (!value.IsList()) throw wrong("a list of lists of numbers");
      std::vector<Config> items;
      for (std::size_t i = 0; i < value.AsList().size(); ++i) {
        items.push_back(CheckVector(*this, value.AsList()[i], what + "[" + std::to_string(i) + "]"));
      }
      return Config::List(std::move(items), value.location());
    }
    case ParameterType::kStringList:
      if (!value.IsList()) throw wrong("a list of strings");
      for (const auto& item : value.AsList()) {
        if (!item.IsString()) {
          throw ConfigError(item.location(), what + " must hold only strings, got " + item.TypeName());
        }
      }
      return value;
    case ParameterType::kMapList: {
      if (entry == nullptr) {
        throw ContractError("parameter '" + name + "' is a map list without an entry schema");
      }
      const std::string keys = "{" + JoinNames(entry->Names()) + "}";
      if (!value.IsList()) {
        throw ConfigError(value.location(), what + " must be a list of maps with keys " + keys + ", got " +
                                                value.TypeName() +
                                                (value.IsMap() ? "" : " " + value.ToString()));
      }
      std::vector<Config> items;
      for (std::size_t i = 0; i < value.AsList().size(); ++i) {
        const Config& item = value.AsList()[i];
        const std::string item_name = "'" + name + "[" + std::to_string(i) + "]'" +
                                      (context.empty() ? "" : " in " + context);
        if (!item.IsMap()) {
          throw ConfigError(item.location(), item_name + " must be a map with keys " + keys + ", got " +
                                                 item.TypeName() + (item.IsList() ? "" : " " + item.ToString()));
        }
        items.push_back(entry->Apply(item, item_name));
      }
      return Config::List(std::move(items), value.location());
    }
  }
  return value;
}

std::string Parameter::Describe() const {
  std::string s = ParameterTypeName(type);
  if ((type == ParameterType::kVector || type == ParameterType::kVectorList) && size >= 0) {
    s += "(" + std::to_string(size) + ")";
  }
  if (!unit.empty() && unit != "1") s += " [" + unit + "]";
  if (HasRange(*this)) s += " in " + RangeText(*this);
  if (!choices.empty()) s += " one of {" + JoinNames(choices) + "}";
  if (type == ParameterType::kMapList && entry != nullptr) {
    s += " of {";
    const auto& keys = entry->parameters();
    for (std::size_t i = 0; i < keys.size(); ++i) s += (i ? "; " : "") + keys[i].name + ": " + keys[i].Describe();
    s += "}";
  }
  s += IsRequired() ? ", required" : ", default " + default_value.ToString();
  return s;
}

Parameter& ParameterSchema::AddBool(const std::string& name, bool default_value, const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kBool;
  p.default_value = Config::Bool(default_value);
  p.doc = doc;
  return Add(std::move(p));
}
Parameter& ParameterSchema::AddInt(const std::string& name, std::int64_t default_value, const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kInt;
  p.default_value = Config::Int(default_value);
  p.unit = "1";
  p.doc = doc;
  return Add(std::move(p));
}
Parameter& ParameterSchema::AddDouble(const std::string& name, double default_value, const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kDouble;
  p.default_value = Config::Double(default_value);
  p.unit = "1";
  p.doc = doc;
  return Add(std::move(p));
}
Parameter& ParameterSchema::AddString(const std::string& name, const std::string& default_value,
                                      const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kString;
  p.default_value = Config::String(default_value);
  p.doc = doc;
  return Add(std::move(p));
}
Parameter& ParameterSchema::AddVector(const std::string& name, const Eigen::VectorXd& default_value,
                                      const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kVector;
  p.default_value = Config::Vector(default_value);
  p.unit = "1";
  p.doc = doc;
  return Add(std::move(p));
}
Parameter& ParameterSchema::AddVectorList(const std::string& name, const std::vector<Eigen::VectorXd>& default_value,
                                          const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kVectorList;
  p.default_value = Config::VectorList(default_value);
  p.unit = "1";
  p.doc = doc;
  return Add(std::move(p));
}
Parameter& ParameterSchema::AddStringList(const std::string& name, const std::vector<std::string>& default_value,
                                          const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kStringList;
  p.default_value = Config::StringList(default_value);
  p.doc = doc;
  return Add(std::move(p));
}

Parameter& ParameterSchema::AddMapList(const std::string& name, ParameterSchema entry, const std::string& doc) {
  Parameter p;
  p.name = name;
  p.type = ParameterType::kMapList;
  p.default_value = Config::List();
  p.doc = doc;
  p.entry = std::make_shared<const ParameterSchema>(std::move(entry));
  return Add(std::move(p));
}

Parameter& ParameterSchema::Add(Parameter parameter) {
  if (!IsValidPluginId(parameter.name)) {
    throw ContractError("parameter name '" + parameter.name + "' is not of the form [a-z][a-z0-9_]*");
  }
  if (Find(parameter.name) != nullptr) {
    throw ContractError("parameter '" + parameter.name + "' is declared twice");
  }
  parameters_.push_back(std::move(parameter));
  return parameters_.back();
}

const Parameter* ParameterSchema::Find(const std::string& name) const {
  for (const auto& p : parameters_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> ParameterSchema::Names() const {
  std::vector<std::string> names;
  for (const auto& p : parameters_) names.push_back(p.name);
  return names;
}

Config ParameterSchema::Apply(const Config& user, const std::string& context) const {
  const std::string in = context.empty() ? "the config" : context;
  if (!user.IsNull() && !user.IsMap()) {
    throw ConfigError(user.location(), in + " must be a map of parameters, got " + user.TypeName());
  }
  if (user.IsMap()) {
    for (const auto& [key, value] : user.Entries()) {
      if (Find(key) != nullptr) continue;
      std::string problem = "unknown key '" + key + "' in " + in;
      if (parameters_.empty()) {
        problem += ", which takes no parameters";
      } else {
        const std::string near = SuggestNearest(key, Names());
        if (!near.empty()) problem += "; did you mean '" + near + "'?";
        problem += " Valid keys: " + JoinNames(Names());
      }
      (void)value;
      throw ConfigError(user.KeyLocation(key), problem);
    }
  }
  Config complete = Config::Map({}, user.location());
  for (const auto& p : parameters_) {
    const Config* given = user.IsMap() ? user.Find(p.name) : nullptr;
    if (given == nullptr) {
      if (p.IsRequired()) {
        throw ConfigError(user.location(), "missing required parameter '" + p.name + "' in " + in + " (" +
                                               p.Describe() + ": " + p.doc + ")");
      }
      complete.Set(p.name, p.default_value);
    } else {
      complete.Set(p.name, p.Check(*given, in));
    }
  }
  return complete;
}

void ParameterSchema::Validate(const std::string& owner) const {
  for (const auto& p : parameters_) {
    if (p.doc.empty()) throw ContractError(owner + ": parameter '" + p.name + "' has no documentation");
    if (p.minimum > p.maximum) throw ContractError(owner + ": parameter '" + p.name + "' has an empty range");
    if (p.type == ParameterType::kMapList) {
      if (p.entry == nullptr) throw ContractError(owner + ": parameter '" + p.name + "' is a map list without an entry schema");
      if (p.entry->empty()) throw ContractError(owner + ": parameter '" + p.name + "' is a map list whose entries have no keys");
      p.entry->Validate(owner + ": the entries of parameter '" + p.name + "'");
    } else if (p.entry != nullptr) {
      throw ContractError(owner + ": parameter '" + p.name + "' is a " + ParameterTypeName(p.type) +
                          " with an entry schema, which only map lists have");
    }
    if (p.IsRequired()) continue;
    try {
      p.Check(p.default_value, owner);
    } catch (const ConfigError& e) {
      throw ContractError(owner + ": the default of parameter '" + p.name + "' does not fit it: " + e.problem());
    }
  }
}

DEXPLAN_SDK_NAMESPACE_END
