#include "config_file.h"

#include <cerrno>
#include <charconv>
#include <system_error>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace dexplan::conformance {

namespace {

// A plugin's config is a few lines; these bound what a file (or its aliases) can make the checker build.
constexpr std::uintmax_t kMaxFileBytes = 1 << 20;
constexpr int kMaxDepth = 32;
constexpr std::size_t kMaxValues = 100000;

bool OneOf(const std::string& text, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    if (text == w) return true;
  }
  return false;
}

// Only what YAML's core schema calls a number: digits with an optional sign, point and exponent (no hex, no
// "inf" or "nan" words, which from_chars would take).
bool LooksNumeric(const std::string& text) {
  bool digit = false;
  for (char c : text) {
    if (c >= '0' && c <= '9') {
      digit = true;
    } else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') {
      return false;
    }
  }
  return digit;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  SourceLocation At(const YAML::Mark& mark) const {
    SourceLocation where;
    where.file = file_;
    where.line = mark.line >= 0 ? mark.line + 1 : 1;
    where.column = mark.column >= 0 ? mark.column + 1 : 1;
    return where;
  }

  Config Value(const YAML::Node& node, int depth) {
    const SourceLocation where = At(node.Mark());
    if (depth > kMaxDepth) {
      throw ConfigError(where, "the config nests deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    if (++values_ > kMaxValues) {
      throw ConfigError(where, "the config holds more than " + std::to_string(kMaxValues) +
                                   " values (with its aliases expanded); a plugin config is a short map");
    }
    switch (node.Type()) {
      case YAML::NodeType::Scalar: return Scalar(node, where);
      case YAML::NodeType::Sequence: {
        std::vector<Config> items;
        for (const YAML::Node& item : node) items.push_back(Value(item, depth + 1));
        return Config::List(std::move(items), where);
      }
      case YAML::NodeType::Map: {
        Config map = Config::Map({}, where);
        for (const auto& entry : node) {
          const SourceLocation key_at = At(entry.first.Mark());
          if (!entry.first.IsScalar()) throw ConfigError(key_at, "a key must be a parameter name, not a list or a map");
          const std::string& key = entry.first.Scalar();
          if (map.Has(key)) {
            throw ConfigError(key_at, "the key '" + key + "' is given twice (first on line " +
                                          std::to_string(map.KeyLocation(key).line) + ")");
          }
          map.Set(key, Value(entry.second, depth + 1), key_at);
        }
        return map;
      }
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined: break;
    }
    Config null;
    null.set_location(where);
    return null;
  }

 private:
  static Config Scalar(const YAML::Node& node, const SourceLocation& where) {
    const std::string& text = node.Scalar();
    if (node.Tag() == "!") return Config::String(text, where);  // quoted
    if (OneOf(text, {"~", "null", "Null", "NULL"})) {
      Config null;
      null.set_location(where);
      return null;
    }
    if (OneOf(text, {"true", "True", "TRUE"})) return Config::Bool(true, where);
    if (OneOf(text, {"false", "False", "FALSE"})) return Config::Bool(false, where);
    const double inf = std::numeric_limits<double>::infinity();
    if (OneOf(text, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})) return Config::Double(inf, where);
    if (OneOf(text, {"-.inf", "-.Inf", "-.INF"})) return Config::Double(-inf, where);
    if (OneOf(text, {".nan", ".NaN", ".NAN"})) return Config::Double(std::numeric_limits<double>::quiet_NaN(), where);
    if (!LooksNumeric(text)) return Config::String(text, where);
    const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
    const char* end = text.data() + text.size();
    std::int64_t integer = 0;
    const auto as_int = std::from_chars(begin, end, integer);
    if (as_int.ptr == end) {
      if (as_int.ec == std::errc::result_out_of_range) {
        throw ConfigError(where, "the integer " + text + " does not fit in 64 bits");
      }
      if (as_int.ec == std::errc()) return Config::Int(integer, where);
    }
    double number = 0.0;
    const auto as_double = std::from_chars(begin, end, number);
    if (as_double.ptr == end && as_double.ec == std::errc()) return Config::Double(number, where);
    return Config::String(text, where);
  }

  std::string file_;
  std::size_t values_ = 0;
};

}  // namespace

Config ReadConfigFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read the config file " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > kMaxFileBytes) {
    throw InputError("the config file " + path + " is larger than " + std::to_string(kMaxFileBytes >> 10) +
                     " KiB; it should hold one plugin's config map");
  }
  Reader reader(path);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(reader.At(e.mark), "this is not valid YAML: " + e.msg);
  }
  if (documents.size() > 1) {
    throw ConfigError(reader.At(documents[1].Mark()),
                      "a second YAML document (after ---); the file holds one config map");
  }
  if (documents.empty()) return Config();
  const YAML::Node& root = documents.front();
  const Config config = reader.Value(root, 0);
  if (!config.IsNull() && !config.IsMap()) {
    throw ConfigError(config.location(), std::string("the config must be a map of parameter names to values (what "
                                                     "goes under config: in a task file), not a ") +
                                             config.TypeName());
  }
  return config;
}

}  // namespace dexplan::conformance
