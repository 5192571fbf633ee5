#include "dexplan/config/yaml_config.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace dexplan {
namespace {

TEST(Yaml, ScalarsGetTheirTypes) {
  const Config c = ParseYaml(
      "a: 1\nb: -2.5e-1\nc: true\nd: hello\ne: \"7\"\nf: ~\ng: .inf\nh: [1, 2.0]\ni: {x: False}\nj: 1e3\n", "t.yaml");
  EXPECT_EQ(c.At("a").type(), Config::Type::kInt);
  EXPECT_DOUBLE_EQ(c.GetDouble("b"), -0.25);
  EXPECT_TRUE(c.GetBool("c"));
  EXPECT_EQ(c.GetString("d"), "hello");
  EXPECT_EQ(c.At("e").type(), Config::Type::kString);  // quoted stays a string
  EXPECT_TRUE(c.At("f").IsNull());
  EXPECT_TRUE(std::isinf(c.GetDouble("g")));
  EXPECT_EQ(c.GetVector("h"), Eigen::Vector2d(1, 2));
  EXPECT_FALSE(c.At("i").GetBool("x"));
  EXPECT_DOUBLE_EQ(c.GetDouble("j"), 1000.0);
}

TEST(Yaml, RemembersWhereEveryKeyAndValueIs) {
  const Config c = ParseYaml("object:\n  box: {size: [1, 2, 3]}\n", "t.yaml");
  const Config& box = c.At("object").At("box");
  EXPECT_EQ(c.At("object").KeyLocation("box").ToString(), "t.yaml:2:3");
  EXPECT_EQ(box.KeyLocation("size").ToString(), "t.yaml:2:9");
  EXPECT_EQ(box.At("size").AsList()[2].location().ToString(), "t.yaml:2:22");
}

TEST(Yaml, MalformedTextGivesThePosition) {
  try {
    ParseYaml("a: [1, 2\nb: 3\n", "t.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().file, "t.yaml");
    EXPECT_GT(e.location().line, 0);
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos);
  }
}

TEST(Yaml, ADuplicateKeyIsAnError) {
  try {
    ParseYaml("a: 1\nb: 2\na: 3\n", "t.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:3:1: key 'a' appears twice in this map (first at line 1)");
  }
}

TEST(Yaml, AnUnreadableFileIsAnInputError) {
  EXPECT_THROW(LoadYamlFile("/nonexistent/x.yaml"), InputError);
  // A folder is named as one, not read as an empty file.
  try {
    LoadYamlFile(std::filesystem::temp_directory_path().string());
    FAIL() << "a folder was read";
  } catch (const ConfigError&) {
    FAIL() << "a folder is not a config error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a folder"), std::string::npos) << e.what();
  }
}

// The problem of the ConfigError that parsing `text` throws ("" when it throws none), with its location.
std::string ProblemOf(const std::string& text, SourceLocation* where = nullptr) {
  try {
    ParseYaml(text, "t.yaml");
  } catch (const ConfigError& e) {
    if (where != nullptr) *where = e.location();
    return e.problem();
  }
  return "";
}

TEST(Yaml, AliasesCopyTheirAnchorsValue) {
  const Config c = ParseYaml("a: &box [1, 2, 3]\nb: *box\nc: {x: &k key}\nd: {*k : 5}\n", "t.yaml");
  EXPECT_EQ(c.GetVector("b"), Eigen::Vector3d(1, 2, 3));
  // The copy keeps the positions of the anchored value.
  EXPECT_EQ(c.At("b").AsList()[0].location().ToString(), "t.yaml:1:10");
  EXPECT_EQ(c.At("d").GetInt("key"), 5);
}

TEST(Yaml, AnAliasInsideItsOwnAnchorIsAnError) {
  SourceLocation where;
  // yaml-cpp itself recurses on this until the stack overflows.
  const std::string problem = ProblemOf("start: [0, 0, 0, 0, 0, 0, 1]\ngoal: &g [1, *g]\n", &where);
  EXPECT_NE(problem.find("the alias *g is used inside its own anchor (&g at line 2)"), std::string::npos) << problem;
  EXPECT_EQ(where.ToString(), "t.yaml:2:14");
  EXPECT_NE(ProblemOf("a: &m {b: [*m]}\n").find("inside its own anchor"), std::string::npos);
}

TEST(Yaml, BillionLaughsStopsQuicklyWithAMessage) {
  // 10 anchors of 10 aliases each: 10^10 values when expanded.
  std::string text = "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  text += "goal: *l9\n";
  const auto start = std::chrono::steady_clock::now();
  SourceLocation where;
  const std::string problem = ProblemOf(text, &where);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(problem.find("aliases expand to more than 100000 values in all"), std::string::npos) << problem;
  EXPECT_GT(where.line, 1);
  EXPECT_LT(seconds, 2.0);
}

TEST(Yaml, DeepNestingIsNamedWithItsLine) {
  const std::string flow = "a: 1\nb: " + std::string(500, '[') + std::string(500, ']') + "\n";
  SourceLocation where;
  std::string problem = ProblemOf(flow, &where);
  EXPECT_NE(problem.find("nested deeper than 64 levels at line 2"), std::string::npos) << problem;
  EXPECT_EQ(where.line, 2);
  // Block maps, one level per line.
  std::string block;
  for (int i = 0; i < 500; ++i) block += std::string(static_cast<std::size_t>(2 * i), ' ') + "k:\n";
  problem = ProblemOf(block, &where);
  EXPECT_NE(problem.find("nested deeper than 64 levels at line 65"), std::string::npos) << problem;
  // 64 levels are fine; aliases count with what they expand to.
  EXPECT_EQ(ProblemOf("a: " + std::string(63, '[') + std::string(63, ']') + "\n"), "");
  const std::string deep = "a: &d " + std::string(40, '[') + std::string(40, ']') + "\nb: " + std::string(30, '[') +
                           "*d" + std::string(30, ']') + "\n";
  problem = ProblemOf(deep, &where);
  EXPECT_NE(problem.find("nested deeper than 64 levels at line 2 (counting what *d expands to)"), std::string::npos)
      << problem;
}

TEST(Yaml, SizesAreLimited) {
  // The whole text.
  SourceLocation where;
  std::string problem = ProblemOf(std::string(YamlLimits::kMaxBytes + 1, '#'), &where);
  EXPECT_NE(problem.find("a task file may have at most 16 MiB"), std::string::npos) << problem;
  EXPECT_EQ(where.ToString(), "t.yaml");
  // One scalar.
  problem = ProblemOf("a: 1\nb: " + std::string((2u << 20), 'x') + "\n", &where);
  EXPECT_NE(problem.find("one value may be at most 1 MiB"), std::string::npos) << problem;
  EXPECT_EQ(where.line, 2);
  // One list.
  std::string list = "a: [";
  for (std::size_t i = 0; i <= YamlLimits::kMaxItems; ++i) list += "0,";
  list += "0]\n";
  problem = ProblemOf(list, &where);
  EXPECT_NE(problem.find("the list that starts at line 1 has more than 100000 entries"), std::string::npos) << problem;
  // A big but legal list is read, and fast.
  std::string big = "a: [";
  for (int i = 0; i < 50000; ++i) big += "1.5,";
  big += "0]\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(ParseYaml(big, "t.yaml").At("a").size(), 50001u);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(Yaml, AFileLargerThanTheLimitIsNotReadWhole) {
  const auto file = std::filesystem::temp_directory_path() / ("dexplan_big_" + std::to_string(getpid()) + ".yaml");
  {
    std::ofstream out(file);
    const std::string line = "# " + std::string(1022, 'x') + "\n";
    for (std::size_t i = 0; i < 17 * 1024; ++i) out << line;
  }
  try {
    LoadYamlFile(file.string());
    ADD_FAILURE() << "a 17 MiB file was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 16 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(Yaml, ASecondDocumentIsAnError) {
  SourceLocation where;
  const std::string problem = ProblemOf("a: 1\nb: 2\n---\nc: 3\n", &where);
  EXPECT_NE(problem.find("a second YAML document starts here"), std::string::npos) << problem;
  EXPECT_EQ(where.line, 3);
  EXPECT_NE(problem.find("(a '---' line)"), std::string::npos) << problem;
  // Without a '---': what yaml-cpp would have dropped silently.
  const std::string implicit = ProblemOf("- a\n- b\nc: 1\n", &where);
  EXPECT_NE(implicit.find("a second YAML document starts here: the document before ends where this line cannot "
                          "continue it"),
            std::string::npos)
      << implicit;
  EXPECT_EQ(where.line, 3);
  // A leading '---' and a closing '...' are one document.
  EXPECT_EQ(ParseYaml("---\na: 1\n...\n", "t.yaml").GetInt("a"), 1);
}

TEST(Yaml, AnyLineEndingsAreRead) {
  for (const std::string& eol : {std::string("\n"), std::string("\r\n"), std::string("\r")}) {
    const Config c = ParseYaml("a: 1" + eol + "b:" + eol + "  - x" + eol + "  - \"y z\"" + eol, "t.yaml");
    ASSERT_TRUE(c.IsMap()) << "line ending " << static_cast<int>(eol.back());
    EXPECT_EQ(c.GetInt("a"), 1);
    EXPECT_EQ(c.At("b").AsStringList(), (std::vector<std::string>{"x", "y z"}));
    EXPECT_EQ(c.At("b").AsList()[1].location().ToString(), "t.yaml:4:5");
  }
}

TEST(Yaml, MalformedYamlIsDescribedInOurWords) {
  struct Case {
    const char* text;
    const char* says;
  };
  for (const Case& c : {Case{"a: [1, 2\nb: 3\n", "not closed with ']'"},
                        Case{"a: {x: 1\n", "not closed with '}'"},
                        Case{"a: 1\n\tb: 2\n", "a tab in the indentation"},
                        Case{"a: *nothing\n", "refers to no anchor"},
                        Case{"a: \"\\q\"\n", "an unknown escape sequence"},
                        Case{"a:\n  b: 1\n c: 2\n", "check the indentation of the keys"},
                        Case{"a: b: c\n", "quote a value that holds ': '"}}) {
    SourceLocation where;
    const std::string problem = ProblemOf(c.text, &where);
    EXPECT_EQ(problem.rfind("malformed YAML: ", 0), 0u) << c.text << " -> " << problem;
    EXPECT_NE(problem.find(c.says), std::string::npos) << c.text << " -> " << problem;
    EXPECT_GT(where.line, 0) << c.text;
    // None of yaml-cpp's own texts.
    for (const char* library : {"end of", "illegal", "not found", "bad file", "unknown token"}) {
      EXPECT_EQ(problem.find(library), std::string::npos) << c.text << " -> " << problem;
    }
  }
}

TEST(Yaml, NumbersBeyondADoubleAreErrors) {
  EXPECT_NE(ProblemOf("a: 1e999\n").find("the number 1e999 is too large for a double"), std::string::npos);
  EXPECT_NE(ProblemOf("a: 99999999999999999999\n").find("is too large"), std::string::npos);
  // .inf and .nan stay numbers here; readers reject them where a finite number is needed (Parameter::Check).
  EXPECT_TRUE(std::isnan(ParseYaml("a: .nan\n", "t.yaml").GetDouble("a")));
}

TEST(Yaml, AQuotedStringTheFileEndsInIsAnError) {
  SourceLocation where;
  for (const char* text : {"a: 1\nb: \"open\n", "a: 1\nb: 'open\n", "a: 1\nb: \"esc\\\"\n", "a: 1\nb: 'it''s\n"}) {
    const std::string problem = ProblemOf(text, &where);
    EXPECT_NE(problem.find("quoted string that starts here is not closed before the end of the file"),
              std::string::npos)
        << text << " -> " << problem;
    EXPECT_EQ(where.line, 2) << text;
    EXPECT_EQ(where.column, 4) << text;
  }
  // Closed ones, over lines too, with escapes and doubled quotes, are read.
  const Config c = ParseYaml("a: \"x\\\"y\"\nb: 'it''s'\nc: \"two\n  lines\"\n", "t.yaml");
  EXPECT_EQ(c.GetString("a"), "x\"y");
  EXPECT_EQ(c.GetString("b"), "it's");
  EXPECT_EQ(c.GetString("c"), "two lines");
}

TEST(Yaml, BytesThatAreNotUtf8AreErrorsAtTheirPosition) {
  SourceLocation where;
  struct Case {
    std::string text;
    int line, column;
    const char* byte;
  };
  for (const Case& c : {Case{"a: 1\nb: k\xff\n", 2, 5, "0xFF"},                // never in UTF-8
                        Case{"# caf\xe9\na: 1\n", 1, 6, "0xE9"},               // Latin-1, in a comment
                        Case{"a: \xc0\xaf\n", 1, 4, "0xC0"},                    // an overlong '/'
                        Case{"a: \xed\xa0\x80\n", 1, 4, "0xED"},               // a UTF-16 surrogate
                        Case{"a: \xf4\x90\x80\x80\n", 1, 4, "0xF4"},          // past U+10FFFF
                        Case{"a: x\xe2\x82", 1, 5, "0xE2"}}) {                  // cut short at the end
    const std::string problem = ProblemOf(c.text, &where);
    EXPECT_NE(problem.find(std::string("byte ") + c.byte + " is not UTF-8 text"), std::string::npos) << problem;
    EXPECT_EQ(where.line, c.line) << problem;
    EXPECT_EQ(where.column, c.column) << problem;
  }
  // Control characters other than tab and line breaks: yaml-cpp would take a NUL near the start for UTF-16.
  for (const Case& c : {Case{std::string("'\0'x: 1\n", 8), 1, 2, "0x00"}, Case{"a: 1\nb: \x01\n", 2, 4, "0x01"},
                        Case{"a: \"x\x7f\"\n", 1, 6, "0x7F"}}) {
    const std::string problem = ProblemOf(c.text, &where);
    EXPECT_NE(problem.find(std::string("byte ") + c.byte + " is a control character"), std::string::npos) << problem;
    EXPECT_EQ(where.line, c.line) << problem;
    EXPECT_EQ(where.column, c.column) << problem;
  }
  EXPECT_EQ(ParseYaml("a:\t1\n", "t.yaml").GetInt("a"), 1);  // a tab is text
  // Two-, three- and four-byte characters and a byte order mark are text.
  const Config ok = ParseYaml("\xef\xbb\xbf" "a: \"\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96\"\n", "t.yaml");
  EXPECT_EQ(ok.GetString("a"), "\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96");
}

}  // namespace
}  // namespace dexplan
