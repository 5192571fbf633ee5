#include "dexplan/config/yaml_config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace dexplan {

namespace {

SourceLocation At(const YAML::Mark& mark, const std::string& file) {
  SourceLocation where;
  where.file = file;
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

// What YAML's core schema calls an integer ([-+]?[0-9]+) and a float
// ([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?), matched by hand (std::regex is slow to build and
// trips GCC 12's -Wmaybe-uninitialized under the sanitizers).
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

std::size_t Digits(const std::string& s, std::size_t i) {
  while (i < s.size() && IsDigit(s[i])) ++i;
  return i;
}

bool IsYamlInt(const std::string& s) {
  const std::size_t start = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  return start < s.size() && Digits(s, start) == s.size();
}

bool IsYamlFloat(const std::string& s) {
  std::size_t i = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  const std::size_t integer_end = Digits(s, i);
  bool mantissa = integer_end > i;
  i = integer_end;
  if (i < s.size() && s[i] == '.') {
    const std::size_t fraction_end = Digits(s, i + 1);
    mantissa = mantissa || fraction_end > i + 1;
    i = fraction_end;
  }
  if (!mantissa) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t e = i + 1;
    if (e < s.size() && (s[e] == '-' || s[e] == '+')) ++e;
    const std::size_t exponent_end = Digits(s, e);
    if (exponent_end == e) return false;
    i = exponent_end;
  }
  return i == s.size();
}

Config PlainScalar(const std::string& s, const SourceLocation& where) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return Config();
  if (s == "true" || s == "True" || s == "TRUE") return Config::Bool(true, where);
  if (s == "false" || s == "False" || s == "FALSE") return Config::Bool(false, where);
  if (IsYamlInt(s)) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (errno == 0) return Config::Int(v, where);
    throw ConfigError(where, "the integer " + s + " is too large");
  }
  if (IsYamlFloat(s)) return Config::Double(std::strtod(s.c_str(), nullptr), where);
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf") {
    return Config::Double(std::numeric_limits<double>::infinity(), where);
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return Config::Double(-std::numeric_limits<double>::infinity(), where);
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return Config::Double(std::numeric_limits<double>::quiet_NaN(), where);
  return Config::String(s, where);
}

Config Convert(const YAML::Node& node, const std::string& file) {
  const SourceLocation where = At(node.Mark(), file);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: {
      Config c;
      c.set_location(where);
      return c;
    }
    case YAML::NodeType::Scalar:
      // yaml-cpp tags quoted scalars "!" and plain ones "?".
      if (node.Tag() == "!") return Config::String(node.Scalar(), where);
      return PlainScalar(node.Scalar(), where);
    case YAML::NodeType::Sequence: {
      std::vector<Config> items;
      for (const auto& item : node) items.push_back(Convert(item, file));
      return Config::List(std::move(items), where);
    }
    case YAML::NodeType::Map: {
      Config map = Config::Map({}, where);
      for (const auto& kv : node) {
        const SourceLocation key_at = At(kv.first.Mark(), file);
        if (!kv.first.IsScalar()) throw ConfigError(key_at, "map keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (map.Has(key)) {
          throw ConfigError(key_at, "key '" + key + "' appears twice in this map (first at line " +
                                        std::to_string(map.KeyLocation(key).line) + ")");
        }
        map.Set(key, Convert(kv.second, file), key_at);
      }
      return map;
    }
  }
  return Config();
}

}  // namespace

Config ParseYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(At(e.mark, file), "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(At(e.mark, file), "malformed YAML: " + e.msg);
  }
  Config c = Convert(root, file);
  if (!c.location().IsKnown()) {
    SourceLocation where;
    where.file = file;
    where.line = 1;
    where.column = 1;
    c.set_location(where);
  }
  return c;
}

Config LoadYamlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return ParseYaml(text.str(), path);
}

}  // namespace dexplan
