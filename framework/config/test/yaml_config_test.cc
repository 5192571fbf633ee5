#include "dexplan/config/yaml_config.h"

#include <cmath>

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
}

}  // namespace
}  // namespace dexplan
