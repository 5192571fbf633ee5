#include "dexplan/sdk/errors.h"

#include <gtest/gtest.h>

namespace dexplan {
namespace {

TEST(SuggestNearest, FindsPlausibleMisspellings) {
  const std::vector<std::string> keys = {"friction", "weight", "robot", "environment"};
  EXPECT_EQ(SuggestNearest("frction", keys), "friction");
  EXPECT_EQ(SuggestNearest("fritcion", keys), "friction");  // a transposition is one edit
  EXPECT_EQ(SuggestNearest("Weight", keys), "weight");
  EXPECT_EQ(SuggestNearest("enviroment", keys), "environment");
  EXPECT_EQ(SuggestNearest("radius", {"fingertip_radius", "fingers"}), "fingertip_radius");
  EXPECT_EQ(SuggestNearest("xyz", keys), "");
  EXPECT_EQ(SuggestNearest("anything", {}), "");
}

TEST(NearestNames, SortsByDistance) {
  EXPECT_EQ(NearestNames("quasistatc", {"force_closure", "quasidynamic", "quasistatic"}, 2),
            (std::vector<std::string>{"quasistatic", "quasidynamic"}));
}

TEST(Errors, CarryKindLocationAndExitCode) {
  const ConfigError e(SourceLocation{"task.yaml", 3, 7}, "bad value");
  EXPECT_STREQ(e.what(), "task.yaml:3:7: bad value");
  EXPECT_EQ(e.problem(), "bad value");
  EXPECT_EQ(e.kind(), ErrorKind::kConfig);
  EXPECT_EQ(e.exit_code(), 2);
  EXPECT_EQ(InputError("x").exit_code(), 2);
  EXPECT_EQ(PluginError(ErrorKind::kPluginNotFound, "x").exit_code(), 3);
  EXPECT_EQ(ContractError("x").exit_code(), 3);
  EXPECT_STREQ(ConfigError(SourceLocation{}, "no place").what(), "no place");
  EXPECT_EQ((SourceLocation{"f.yaml", 0, 0}).ToString(), "f.yaml");
}

}  // namespace
}  // namespace dexplan
