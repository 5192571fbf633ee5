#pragma once
/// @file
/// The Config value tree that plugins receive, and the parameter schema each plugin declares.
///
/// A Config is a tree of null, bool, integer, double, string, list and map values, each remembering where it came
/// from (file, line, column). The host reads a plugin's `config:` block from the task file into a Config, checks it
/// against the plugin's ParameterSchema (unknown keys, types, ranges), fills in the defaults, and hands the result
/// to the plugin. Plugins never see YAML.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

class DEXPLAN_SDK_API Config {
 public:
  enum class Type : std::uint8_t { kNull, kBool, kInt, kDouble, kString, kList, kMap };
  using Entry = std::pair<std::string, Config>;

  /// A null value.
  Config() = default;
  static Config Bool(bool value, SourceLocation where = {});
  static Config Int(std::int64_t value, SourceLocation where = {});
  static Config Double(double value, SourceLocation where = {});
  static Config String(std::string value, SourceLocation where = {});
  static Config List(std::vector<Config> items = {}, SourceLocation where = {});
  static Config Map(std::vector<Entry> entries = {}, SourceLocation where = {});
  /// A list of doubles.
  static Config Vector(const Eigen::VectorXd& values, SourceLocation where = {});
  /// A list of lists of doubles.
  static Config VectorList(const std::vector<Eigen::VectorXd>& values, SourceLocation where = {});
  /// A list of strings.
  static Config StringList(const std::vector<std::string>& values, SourceLocation where = {});

  Type type() const { return type_; }
  /// "null", "bool", "integer", "number", "string", "list" or "map".
  const char* TypeName() const;
  static const char* TypeName(Type type);
  const SourceLocation& location() const { return location_; }
  void set_location(SourceLocation where) { location_ = std::move(where); }

  bool IsNull() const { return type_ == Type::kNull; }
  bool IsBool() const { return type_ == Type::kBool; }
  bool IsInt() const { return type_ == Type::kInt; }
  /// True for doubles and integers.
  bool IsNumber() const { return type_ == Type::kDouble || type_ == Type::kInt; }
  bool IsString() const { return type_ == Type::kString; }
  bool IsList() const { return type_ == Type::kList; }
  bool IsMap() const { return type_ == Type::kMap; }

  // Typed access. Each throws ConfigError (with this value's location) when the type is wrong.
  bool AsBool() const;
  std::int64_t AsInt() const;
  /// Integers are accepted as doubles.
  double AsDouble() const;
  const std::string& AsString() const;
  const std::vector<Config>& AsList() const;
  /// A list of numbers.
  Eigen::VectorXd AsVector() const;
  /// A list of lists of numbers.
  std::vector<Eigen::VectorXd> AsVectorList() const;
  std::vector<std::string> AsStringList() const;

  // Maps keep their keys in the order they were written.
  const std::vector<Entry>& Entries() const;
  std::vector<std::string> Keys() const;
  bool Has(const std::string& key) const { return Find(key) != nullptr; }
  /// The value of `key`, or nullptr. Throws ConfigError when this is not a map.
  const Config* Find(const std::string& key) const;
  /// The value of `key`. Throws ConfigError naming the valid keys when it is missing.
  const Config& At(const std::string& key) const;
  /// Sets (replacing) or appends `key`. Turns a null value into a map. `key_location` is where the key itself
  /// was written (defaults to the value's location).
  void Set(const std::string& key, Config value, SourceLocation key_location = {});
  /// Where `key` was written in the source, or the map's location when unknown.
  SourceLocation KeyLocation(const std::string& key) const;
  /// Appends to a list. Turns a null value into a list.
  void Append(Config value);
  std::size_t size() const;

  /// Shorthands for At(key).AsX().
  bool GetBool(const std::string& key) const { return At(key).AsBool(); }
  std::int64_t GetInt(const std::string& key) const { return At(key).AsInt(); }
  double GetDouble(const std::string& key) const { return At(key).AsDouble(); }
  const std::string& GetString(const std::string& key) const { return At(key).AsString(); }
  Eigen::VectorXd GetVector(const std::string& key) const { return At(key).AsVector(); }
  std::vector<Eigen::VectorXd> GetVectorList(const std::string& key) const { return At(key).AsVectorList(); }

  /// Compact one-line rendering in YAML flow style, e.g. {radius: 0.15, fingers: 3}.
  std::string ToString() const;
  /// Structural equality (locations are ignored).
  bool operator==(const Config& other) const;
  bool operator!=(const Config& other) const { return !(*this == other); }

 private:
  [[noreturn]] void ThrowWrongType(const char* wanted) const;

  Type type_ = Type::kNull;
  bool bool_ = false;
  std::int64_t int_ = 0;
  double double_ = 0.0;
  std::string string_;
  std::vector<Config> list_;
  std::vector<Entry> map_;
  std::vector<SourceLocation> key_locations_;  // parallel to map_
  SourceLocation location_;
};

/// The type of a plugin parameter.
enum class ParameterType : std::uint8_t {
  kBool,
  kInt,
  kDouble,
  kString,      ///< optionally restricted to a set of choices
  kVector,      ///< a list of numbers, optionally of a fixed size
  kVectorList,  ///< a list of lists of numbers, each optionally of a fixed size
  kStringList,
  kMapList,     ///< a list of maps, each checked against the parameter's entry schema (SDK 2.1)
};
DEXPLAN_SDK_API const char* ParameterTypeName(ParameterType type);

class ParameterSchema;

/// One parameter of a plugin: name, type, default, unit, range and one line of documentation.
struct DEXPLAN_SDK_API Parameter {
  std::string name;
  ParameterType type = ParameterType::kDouble;
  /// Null for a required parameter (one without a default).
  Config default_value;
  /// The unit, e.g. "m", "rad", "N", "s"; "1" for dimensionless numbers; "" when not a quantity.
  std::string unit;
  /// Inclusive bounds on numbers (each element for vectors).
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  /// For kVector: the length; for kVectorList: the length of each entry; -1 for any.
  int size = -1;
  /// For kString: the allowed values (empty = any).
  std::vector<std::string> choices;
  std::string doc;
  /// For kMapList: the schema every entry of the list is checked against (unknown keys, types, ranges, required
  /// keys; defaults filled in). Null for the other types. Appended in SDK 2.1.
  std::shared_ptr<const ParameterSchema> entry;

  bool IsRequired() const { return default_value.IsNull(); }

  // Chainable setters, for declaring schemas.
  Parameter& Unit(std::string u) { unit = std::move(u); return *this; }
  Parameter& Range(double lo, double hi) { minimum = lo; maximum = hi; return *this; }
  Parameter& Min(double lo) { minimum = lo; return *this; }
  Parameter& Max(double hi) { maximum = hi; return *this; }
  Parameter& Size(int n) { size = n; return *this; }
  Parameter& Choices(std::vector<std::string> c) { choices = std::move(c); return *this; }
  Parameter& Doc(std::string d) { doc = std::move(d); return *this; }
  Parameter& Required() { default_value = Config(); return *this; }

  /// Checks one value against this parameter; throws ConfigError (at the value's location) when it does not fit.
  /// Integers given for a double parameter are converted.
  Config Check(const Config& value, const std::string& context) const;
  /// "double [m] in [0, inf), default 0.15"; for a map list, also every entry key:
  /// "map list of {link: string, required; radius: double [m] in (0, inf), default 0.01}, default []".
  std::string Describe() const;
};

/// The parameters a plugin accepts. Declared once by the plugin; used to check configs strictly and to document
/// the plugin (`dexplan plugins --verbose`).
class DEXPLAN_SDK_API ParameterSchema {
 public:
  Parameter& AddBool(const std::string& name, bool default_value, const std::string& doc);
  Parameter& AddInt(const std::string& name, std::int64_t default_value, const std::string& doc);
  Parameter& AddDouble(const std::string& name, double default_value, const std::string& doc);
  Parameter& AddString(const std::string& name, const std::string& default_value, const std::string& doc);
  Parameter& AddVector(const std::string& name, const Eigen::VectorXd& default_value, const std::string& doc);
  Parameter& AddVectorList(const std::string& name, const std::vector<Eigen::VectorXd>& default_value,
                           const std::string& doc);
  Parameter& AddStringList(const std::string& name, const std::vector<std::string>& default_value,
                           const std::string& doc);
  /// A list of maps (default: the empty list), each entry checked against `entry` as a config is against its
  /// schema: unknown keys (naming the nearest), types, ranges, required keys, and the entry's defaults filled in.
  /// An entry schema may hold map lists of its own.
  Parameter& AddMapList(const std::string& name, ParameterSchema entry, const std::string& doc);
  /// Adds a fully described parameter. Throws ContractError if the name is taken or not [a-z][a-z0-9_]*.
  Parameter& Add(Parameter parameter);

  const std::vector<Parameter>& parameters() const { return parameters_; }
  const Parameter* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  bool empty() const { return parameters_.empty(); }

  /// Checks `user` (a map, or null for "all defaults") against the schema and returns the complete config: every
  /// parameter present, defaults filled in, integers converted where doubles are expected. Throws ConfigError for
  /// an unknown key (naming the nearest valid one), a wrong type, a value out of range or a missing required
  /// parameter. `context` names the block in messages, e.g. "robot 'free_spheres' config".
  Config Apply(const Config& user, const std::string& context) const;

  /// Checks that every declared default fits its own parameter. Throws ContractError naming the parameter.
  void Validate(const std::string& owner) const;

 private:
  std::vector<Parameter> parameters_;
};

DEXPLAN_SDK_NAMESPACE_END
