#include "dexplan/config/yaml_config.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

namespace dexplan {

namespace {

// The position of a mark in a text whose first line is line `first_line` of `file`.
SourceLocation At(const YAML::Mark& mark, const std::string& file, int first_line) {
  SourceLocation where;
  where.file = file;
  if (mark.line >= 0) {
    where.line = mark.line + first_line;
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
    throw ConfigError(where, "the integer " + s + " is too large (integers are at most 9223372036854775807 in magnitude)");
  }
  if (IsYamlFloat(s)) {
    const double v = std::strtod(s.c_str(), nullptr);
    if (std::isinf(v)) throw ConfigError(where, "the number " + s + " is too large for a double (at most about 1.8e308)");
    return Config::Double(v, where);
  }
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf") {
    return Config::Double(std::numeric_limits<double>::infinity(), where);
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return Config::Double(-std::numeric_limits<double>::infinity(), where);
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return Config::Double(std::numeric_limits<double>::quiet_NaN(), where);
  return Config::String(s, where);
}

// yaml-cpp's messages in dexplan's words: what is wrong and what to do. Messages not listed keep a generic text.
std::string DescribeYamlProblem(const std::string& msg) {
  struct Known {
    const char* prefix;
    const char* text;
  };
  static const Known kKnown[] = {
      {YAML::ErrorMsg::END_OF_MAP_FLOW, "a map opened with '{' is not closed with '}'"},
      {YAML::ErrorMsg::END_OF_SEQ_FLOW, "a list opened with '[' is not closed with ']'"},
      {YAML::ErrorMsg::END_OF_MAP, "a map ends in the middle of an entry: check the indentation of the keys"},
      {YAML::ErrorMsg::END_OF_SEQ, "a list ends in the middle of an entry: check the indentation of the '- ' lines"},
      {YAML::ErrorMsg::FLOW_END, "a ']' or '}' that closes nothing"},
      {YAML::ErrorMsg::BLOCK_ENTRY, "a '- ' list entry where none can start: check the indentation"},
      {YAML::ErrorMsg::MAP_KEY, "a '? ' key where none can start: check the indentation"},
      {YAML::ErrorMsg::MAP_VALUE,
       "a ':' where no value can start: check the indentation, or quote a value that holds ': '"},
      {YAML::ErrorMsg::TAB_IN_INDENTATION, "a tab in the indentation: YAML indents with spaces only"},
      {YAML::ErrorMsg::UNKNOWN_ANCHOR,
       "an alias (*name) refers to no anchor: define it (&name) before its first use"},
      {YAML::ErrorMsg::ALIAS_NOT_FOUND, "a '*' without an alias name after it: quote a value that starts with '*'"},
      {YAML::ErrorMsg::ANCHOR_NOT_FOUND, "a '&' without an anchor name after it: quote a value that starts with '&'"},
      {YAML::ErrorMsg::CHAR_IN_ALIAS, "an alias name (*name) with a character not allowed in it"},
      {YAML::ErrorMsg::CHAR_IN_ANCHOR, "an anchor name (&name) with a character not allowed in it"},
      {YAML::ErrorMsg::MULTIPLE_ANCHORS, "a value with two anchors (&name): give it one"},
      {YAML::ErrorMsg::MULTIPLE_TAGS, "a value with two tags (!tag): give it one at most"},
      {YAML::ErrorMsg::MULTIPLE_ALIASES, "two aliases (*name) for one value: give one"},
      {YAML::ErrorMsg::ALIAS_CONTENT, "an alias (*name) with a value or tag of its own: an alias stands alone"},
      {YAML::ErrorMsg::EOF_IN_SCALAR, "a quoted string is not closed before the end of the file"},
      {YAML::ErrorMsg::DOC_IN_SCALAR, "a '---' or '...' line inside a quoted string"},
      {YAML::ErrorMsg::CHAR_IN_SCALAR, "a character that cannot be in a plain value here: quote the value"},
      {YAML::ErrorMsg::SINGLE_QUOTED_CHAR, "a character that cannot be in a single-quoted string"},
      {YAML::ErrorMsg::INVALID_ESCAPE, "an unknown escape sequence in a double-quoted string (write \\\\ for a backslash)"},
      {YAML::ErrorMsg::INVALID_HEX, "a \\x, \\u or \\U escape without its hex digits in a double-quoted string"},
      {YAML::ErrorMsg::INVALID_UNICODE, "an escape that is no Unicode character in a double-quoted string"},
      {YAML::ErrorMsg::ZERO_INDENT_IN_BLOCK, "a block scalar ('|' or '>') with indentation 0"},
      {YAML::ErrorMsg::CHAR_IN_BLOCK, "an unexpected character after a block scalar's '|' or '>'"},
      {YAML::ErrorMsg::CHAR_IN_TAG_HANDLE, "a tag (!tag) with a character not allowed in it"},
      {YAML::ErrorMsg::TAG_WITH_NO_SUFFIX, "a tag handle (!name!) without a tag after it"},
      {YAML::ErrorMsg::END_OF_VERBATIM_TAG, "a verbatim tag (!<...>) is not closed with '>'"},
      {YAML::ErrorMsg::YAML_DIRECTIVE_ARGS, "a %YAML directive needs exactly one version, e.g. %YAML 1.2"},
      {YAML::ErrorMsg::YAML_VERSION, "a %YAML directive with a version that is not a number, e.g. %YAML 1.2"},
      {YAML::ErrorMsg::YAML_MAJOR_VERSION, "a %YAML directive for a YAML version newer than 1.x"},
      {YAML::ErrorMsg::REPEATED_YAML_DIRECTIVE, "a second %YAML directive"},
      {YAML::ErrorMsg::TAG_DIRECTIVE_ARGS, "a %TAG directive needs a handle and a prefix"},
      {YAML::ErrorMsg::REPEATED_TAG_DIRECTIVE, "a second %TAG directive for the same handle"},
      {YAML::ErrorMsg::UNKNOWN_TOKEN, "a character that cannot start anything here"},
      {YAML::ErrorMsg::BAD_FILE, "lists and maps are nested too deeply"},
  };
  for (const Known& k : kKnown) {
    if (msg.rfind(k.prefix, 0) == 0) return k.text;
  }
  return "the text is not valid YAML here: check the brackets, quotes, colons and indentation around this position";
}

// A finished node: its value, how big and how deep it is, and (for scalars, which can be map keys) its text.
struct Built {
  Config value;
  std::size_t nodes = 1;
  int height = 0;  // 0 for a scalar or null, 1 + the highest child for a list or map
  bool scalar = false;
  std::string text;
  SourceLocation where;
};

// Builds the Config tree from yaml-cpp's parse events, checking the limits as it goes, so that a hostile file
// stops at its first excess (a self-referencing alias, a billion laughs, runaway nesting) instead of exhausting
// memory or the stack.
class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(const std::string& text, const std::string& file, int first_line)
      : text_(text), file_(file), first_line_(first_line) {}

  bool has_root() const { return has_root_; }
  Config TakeRoot() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_++ == 0) return;
    const bool marker = mark.pos >= 0 && static_cast<std::size_t>(mark.pos) + 3 <= text_.size() &&
                        text_.compare(static_cast<std::size_t>(mark.pos), 3, "---") == 0;
    if (marker) {
      throw ConfigError(At(mark, file_, first_line_), "a second YAML document starts here (a '---' line), and a file holds one "
                                         "document: remove the '---' line and what follows it, or move that into a "
                                         "file of its own");
    }
    throw ConfigError(At(mark, file_, first_line_), "a second YAML document starts here: the document before ends where this "
                                       "line cannot continue it (a key after a top-level list, or a '- ' entry "
                                       "after a top-level map); check the indentation");
  }
  void OnDocumentEnd() override {}

  void OnAnchor(const YAML::Mark& /*mark*/, const std::string& name) override { anchor_name_ = name; }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Built b;
    b.where = At(mark, file_, first_line_);
    b.value.set_location(b.where);
    Count(1, b.where);
    Finish(std::move(b), anchor);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Built b;
    b.where = At(mark, file_, first_line_);
    if (value.size() > YamlLimits::kMaxScalarBytes) {
      throw ConfigError(b.where, "a value of " + std::to_string(value.size()) + " bytes starts here; one value may "
                                 "be at most " + std::to_string(YamlLimits::kMaxScalarBytes >> 20) + " MiB");
    }
    Count(1, b.where);
    if (tag == "!") CheckQuoteClosed(mark, b.where);
    // yaml-cpp tags quoted scalars "!" and plain ones "?".
    b.value = tag == "!" ? Config::String(value, b.where) : PlainScalar(value, b.where);
    b.scalar = true;
    b.text = value;
    Finish(std::move(b), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const SourceLocation where = At(mark, file_, first_line_);
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) throw ConfigError(where, "an alias (*name) refers to no anchor");
    const Anchor& a = it->second;
    const std::string name = a.name.empty() ? std::string("the alias") : "*" + a.name;
    if (a.open) {
      throw ConfigError(where, "the alias " + (a.name.empty() ? std::string() : name + " ") +
                                   "is used inside its own anchor (" + (a.name.empty() ? "" : "&" + a.name + " ") +
                                   "at line " + std::to_string(a.built.where.line) +
                                   "), so it would contain itself: write the values out instead");
    }
    alias_nodes_ += a.built.nodes;
    if (alias_nodes_ > YamlLimits::kMaxAliasNodes) {
      throw ConfigError(where, "aliases expand to more than " + std::to_string(YamlLimits::kMaxAliasNodes) +
                                   " values in all (the last one, " + name + ", here); use fewer or smaller aliases");
    }
    CheckDepth(static_cast<int>(stack_.size()) + a.built.height, where, " (counting what " + name + " expands to)");
    Count(a.built.nodes, where);
    Add(Built(a.built));
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    Open(mark, anchor, false);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    Open(mark, anchor, true);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    Built built;  // the list or map so far
    bool map = false;
    YAML::anchor_t anchor = 0;
    std::size_t entries = 0;
    bool have_key = false;
    std::string key;
    SourceLocation key_at;
    std::unordered_map<std::string, int> key_lines;
  };
  struct Anchor {
    std::string name;
    bool open = true;  // its list or map is still being read
    Built built;
  };

  // yaml-cpp reads a quoted string that the file ends inside as if it were closed there.
  void CheckQuoteClosed(const YAML::Mark& mark, const SourceLocation& where) const {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text_.size()) return;
    const std::size_t open = static_cast<std::size_t>(mark.pos);
    const char quote = text_[open];
    if (quote != '"' && quote != '\'') return;  // the mark is not at the quote: nothing to check
    for (std::size_t i = open + 1; i < text_.size(); ++i) {
      if (quote == '"' && text_[i] == '\\') {
        ++i;  // an escape: the next character is never the closing quote
      } else if (text_[i] == quote) {
        if (quote == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' is a quote inside a single-quoted string
        } else {
          return;
        }
      }
    }
    throw ConfigError(where, std::string("the ") + (quote == '"' ? "double" : "single") +
                                 "-quoted string that starts here is not closed before the end of the file: add its "
                                 "closing " + quote);
  }

  void Count(std::size_t nodes, const SourceLocation& where) {
    nodes_ += nodes;
    if (nodes_ > YamlLimits::kMaxNodes) {
      throw ConfigError(where, "the file holds more than " + std::to_string(YamlLimits::kMaxNodes) +
                                   " values (counting what aliases expand to) by here; a task file needs far fewer");
    }
  }

  void CheckDepth(int depth, const SourceLocation& where, const std::string& how) const {
    if (depth > YamlLimits::kMaxDepth) {
      throw ConfigError(where, "lists and maps are nested deeper than " + std::to_string(YamlLimits::kMaxDepth) +
                                   " levels at line " + std::to_string(where.line) + how +
                                   "; a task file needs a few: check for unclosed brackets");
    }
  }

  // Remembers the node of an anchor: when its list or map opens (open) and again when it is complete.
  void Register(YAML::anchor_t anchor, const Built& built, bool open) {
    if (anchor == 0) return;
    const auto [it, added] = anchors_.try_emplace(anchor);
    Anchor& a = it->second;
    if (added) a.name = anchor_name_;
    a.open = open;
    a.built = built;
  }

  void Open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    Frame f;
    f.built.where = At(mark, file_, first_line_);
    CheckDepth(static_cast<int>(stack_.size()) + 1, f.built.where, "");
    Count(1, f.built.where);
    f.built.value = map ? Config::Map({}, f.built.where) : Config::List({}, f.built.where);
    f.built.height = 1;
    f.map = map;
    f.anchor = anchor;
    Register(anchor, f.built, true);
    stack_.push_back(std::move(f));
  }

  void Close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor != 0) Register(f.anchor, f.built, false);
    Add(std::move(f.built));
  }

  void Finish(Built b, YAML::anchor_t anchor) {
    if (anchor != 0) Register(anchor, b, false);
    Add(std::move(b));
  }

  void Add(Built b) {
    if (stack_.empty()) {
      root_ = std::move(b.value);
      has_root_ = true;
      return;
    }
    Frame& top = stack_.back();
    top.built.nodes += b.nodes;
    top.built.height = std::max(top.built.height, b.height + 1);
    if (top.map && !top.have_key) {
      if (!b.scalar) throw ConfigError(b.where, "map keys must be plain names");
      top.key = std::move(b.text);
      top.key_at = b.where;
      top.have_key = true;
      return;
    }
    const std::size_t limit = top.map ? YamlLimits::kMaxMapEntries : YamlLimits::kMaxItems;
    if (++top.entries > limit) {
      throw ConfigError(b.where, std::string(top.map ? "the map" : "the list") + " that starts at line " +
                                     std::to_string(top.built.where.line) + " has more than " +
                                     std::to_string(limit) + " entries by here");
    }
    if (!top.map) {
      top.built.value.Append(std::move(b.value));
      return;
    }
    top.have_key = false;
    const auto [seen, added] = top.key_lines.emplace(top.key, top.key_at.line);
    if (!added) {
      throw ConfigError(top.key_at, "key '" + top.key + "' appears twice in this map (first at line " +
                                        std::to_string(seen->second) + ")");
    }
    top.built.value.Set(top.key, std::move(b.value), top.key_at);
  }

  const std::string& text_;
  const std::string& file_;
  int first_line_ = 1;
  std::vector<Frame> stack_;
  std::unordered_map<YAML::anchor_t, Anchor> anchors_;
  std::string anchor_name_;
  std::size_t nodes_ = 0;
  std::size_t alias_nodes_ = 0;
  int documents_ = 0;
  Config root_;
  bool has_root_ = false;
};

// CRLF and lone CR line breaks as LF (YAML counts each as one line break; yaml-cpp would read a file with CR-only
// line ends as one line).
std::string NormalizeLineBreaks(const std::string& text) {
  if (text.find('\r') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
      continue;
    }
    out += '\n';
    if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
  }
  return out;
}

// YAML files are Unicode text; every one dexplan reads is UTF-8. Refuses the first byte that is not part of a
// well-formed UTF-8 sequence (overlong forms, surrogates and code points past U+10FFFF included), and the control
// characters YAML does not allow in a file (all of C0 but tab, line feed and carriage return, and DEL): yaml-cpp
// would read a file with a NUL byte near its start as UTF-16 or UTF-32, and its positions would not be the file's.
void CheckUtf8(const std::string& text, const std::string& file, int first_line) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char b = bytes[i];
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    const bool control = (b < 0x20 && b != '\t' && b != '\n' && b != '\r') || b == 0x7F;
    if (b < 0x80 && !control) {
      ++i;
      continue;
    }
    if (b >= 0xC2 && b <= 0xDF) {  // a control character matches none of these: length 0
      length = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3;
      if (b == 0xE0) lo = 0xA0;
      if (b == 0xED) hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4;
      if (b == 0xF0) lo = 0x90;
      if (b == 0xF4) hi = 0x8F;
    }
    bool ok = length > 0 && i + length <= n;
    for (std::size_t k = 1; ok && k < length; ++k) {
      const unsigned char c = bytes[i + k];
      ok = k == 1 ? (c >= lo && c <= hi) : (c >= 0x80 && c <= 0xBF);
    }
    if (!ok) {
      SourceLocation where;
      where.file = file;
      where.line = first_line + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(i), '\n'));
      const std::size_t line_start = text.rfind('\n', i == 0 ? 0 : i - 1);
      where.column = static_cast<int>(i - (line_start == std::string::npos || i == 0 ? 0 : line_start + 1)) + 1;
      char hex[8];
      std::snprintf(hex, sizeof(hex), "0x%02X", b);
      if (control) {
        throw ConfigError(where, std::string("byte ") + hex + " is a control character, which a YAML file cannot "
                                                              "hold: remove it (is this a text file?)");
      }
      throw ConfigError(where, std::string("byte ") + hex + " is not UTF-8 text; the file must be UTF-8: save it "
                                                          "with that encoding, or remove the byte");
    }
    i += length;
  }
}

}  // namespace

Config ParseYaml(const std::string& text, const std::string& file, int first_line) {
  if (text.size() > YamlLimits::kMaxBytes) {
    SourceLocation where;
    where.file = file;
    throw ConfigError(where, "the file has " + std::to_string(text.size()) + " bytes; a task file may have at most " +
                                 std::to_string(YamlLimits::kMaxBytes >> 20) + " MiB");
  }
  const std::string normalized = NormalizeLineBreaks(text);
  CheckUtf8(normalized, file, first_line);
  std::istringstream in(normalized);
  TreeBuilder builder(normalized, file, first_line);
  try {
    YAML::Parser parser(in);
    // One document; a second one (after '---') is an error from the builder, at its first line.
    if (parser.HandleNextDocument(builder)) parser.HandleNextDocument(builder);
  } catch (const YAML::Exception& e) {
    throw ConfigError(At(e.mark, file, first_line), "malformed YAML: " + DescribeYamlProblem(e.msg));
  }
  Config c = builder.has_root() ? builder.TakeRoot() : Config();
  if (!c.location().IsKnown()) {
    SourceLocation where;
    where.file = file;
    where.line = first_line;
    where.column = 1;
    c.set_location(where);
  }
  return c;
}

Config LoadYamlFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError("cannot read " + path + ": it is a folder; give the YAML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + path + ": " + std::strerror(errno));
  // At most one byte more than the limit, so that an endless or huge file is not read whole.
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= YamlLimits::kMaxBytes) {
    in.read(buffer, sizeof(buffer));
    if (in.gcount() <= 0) break;
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("cannot read " + path + ": the read failed part way");
  return ParseYaml(text, path);
}

}  // namespace dexplan
