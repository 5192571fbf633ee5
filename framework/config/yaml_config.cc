#include "config/yaml_config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>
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

Config PlainScalar(const std::string& s, const SourceLocation& where) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return Config();
  if (s == "true" || s == "True" || s == "TRUE") return Config::Bool(true, where);
  if (s == "false" || s == "False" || s == "FALSE") return Config::Bool(false, where);
  static const std::regex kInt(R"([-+]?[0-9]+)");
  static const std::regex kFloat(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (std::regex_match(s, kInt)) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (errno == 0) return Config::Int(v, where);
    throw ConfigError(where, "the integer " + s + " is too large");
  }
  if (std::regex_match(s, kFloat)) return Config::Double(std::strtod(s.c_str(), nullptr), where);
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
