#include "dexplan/sdk/config.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace dexplan {
namespace {

SourceLocation At(int line, int column) { return SourceLocation{"t.yaml", line, column}; }

std::string ErrorOf(const ParameterSchema& schema, const Config& config) {
  try {
    schema.Apply(config, "robot 'r' config");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

ParameterSchema Example() {
  ParameterSchema s;
  s.AddInt("fingers", 3, "number of fingers").Range(1, 10);
  s.AddDouble("radius", 0.15, "fingertip radius").Unit("m").Min(0);
  s.AddString("contact", "patch", "contact model").Choices({"point", "patch"});
  s.AddVector("offset", Eigen::Vector3d::Zero(), "offset").Unit("m").Size(3);
  s.AddVectorList("workspaces", {}, "one box per finger").Unit("m").Size(6);
  s.AddBool("enabled", true, "whether it is on");
  return s;
}

TEST(Config, TypedAccessAndLocations) {
  Config map = Config::Map({}, At(1, 1));
  map.Set("a", Config::Int(3, At(2, 4)), At(2, 1));
  map.Set("b", Config::Double(0.5, At(3, 4)));
  map.Set("v", Config::Vector(Eigen::Vector3d(1, 2, 3), At(4, 4)));
  EXPECT_EQ(map.GetInt("a"), 3);
  EXPECT_DOUBLE_EQ(map.GetDouble("a"), 3.0);  // integers read as doubles
  EXPECT_EQ(map.GetVector("v"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(map.KeyLocation("a").column, 1);
  EXPECT_EQ(map.KeyLocation("b").column, 4);  // falls back to the value's location
  EXPECT_EQ(map.Keys(), (std::vector<std::string>{"a", "b", "v"}));
  EXPECT_EQ(map.ToString(), "{a: 3, b: 0.5, v: [1.0, 2.0, 3.0]}");
  try {
    map.At("b").AsString();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:3:4: expected a string, got number 0.5");
  }
  try {
    map.At("missing");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:1:1: missing key 'missing' (keys here: a, b, v)");
  }
  map.Set("a", Config::Bool(true));
  EXPECT_TRUE(map.GetBool("a"));
  EXPECT_EQ(map.size(), 3u);
}

TEST(ParameterSchema, AppliesDefaultsAndConverts) {
  Config user = Config::Map();
  user.Set("radius", Config::Int(1));
  const Config c = Example().Apply(user, "ctx");
  EXPECT_EQ(c.Keys(), (std::vector<std::string>{"fingers", "radius", "contact", "offset", "workspaces", "enabled"}));
  EXPECT_TRUE(c.At("radius").IsNumber());
  EXPECT_EQ(c.At("radius").type(), Config::Type::kDouble);
  EXPECT_EQ(c.GetInt("fingers"), 3);
  EXPECT_EQ(c.GetString("contact"), "patch");
  EXPECT_EQ(Example().Apply(Config(), "ctx").GetInt("fingers"), 3);  // null = all defaults
}

TEST(ParameterSchema, RejectsUnknownKeysWithTheNearestValidOne) {
  Config user = Config::Map({}, At(1, 1));
  user.Set("radiu", Config::Double(0.1, At(2, 9)), At(2, 2));
  EXPECT_EQ(ErrorOf(Example(), user),
            "t.yaml:2:2: unknown key 'radiu' in robot 'r' config; did you mean 'radius'? Valid keys: fingers, radius, "
            "contact, offset, workspaces, enabled");
  ParameterSchema empty;
  EXPECT_EQ(ErrorOf(empty, user), "t.yaml:2:2: unknown key 'radiu' in robot 'r' config, which takes no parameters");
}

// Infinity and NaN are no values of a number parameter, whatever its range (a plugin's arithmetic would take them).
TEST(ParameterSchema, RejectsInfinityAndNaN) {
  auto with = [](const std::string& key, Config value) {
    Config user = Config::Map();
    user.Set(key, std::move(value));
    return ErrorOf(Example(), user);
  };
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(with("radius", Config::Double(inf, At(4, 9))),
            "t.yaml:4:9: 'radius' in robot 'r' config = inf is not a finite number: it must be in [0, inf) m, "
            "written as a number");
  EXPECT_EQ(with("radius", Config::Double(std::nan(""), At(4, 9))),
            "t.yaml:4:9: 'radius' in robot 'r' config = .nan is not a finite number: it must be in [0, inf) m, "
            "written as a number");
  const Config list = Config::List({Config::Int(1, At(7, 14)), Config::Double(-inf, At(7, 17)), Config::Int(2)}, At(7, 13));
  EXPECT_EQ(with("offset", list),
            "t.yaml:7:17: 'offset' in robot 'r' config[1] = -inf is not a finite number: it must be in (-inf, inf) m, "
            "written as a number");
}

TEST(ParameterSchema, RejectsWrongTypesAndRanges) {
  auto with = [](const std::string& key, Config value) {
    Config user = Config::Map();
    user.Set(key, std::move(value));
    return ErrorOf(Example(), user);
  };
  EXPECT_EQ(with("fingers", Config::Double(2.5, At(3, 10))),
            "t.yaml:3:10: 'fingers' in robot 'r' config must be an integer, got number 2.5");
  EXPECT_EQ(with("fingers", Config::Int(11, At(3, 10))),
            "t.yaml:3:10: 'fingers' in robot 'r' config = 11 is out of range: it must be in [1, 10]");
  EXPECT_EQ(with("radius", Config::Double(-1, At(4, 9))),
            "t.yaml:4:9: 'radius' in robot 'r' config = -1 is out of range: it must be in [0, inf) m");
  EXPECT_EQ(with("contact", Config::String("pacth", At(5, 10))),
            "t.yaml:5:10: 'contact' in robot 'r' config = \"pacth\" is not one of point, patch; did you mean 'patch'?");
  EXPECT_EQ(with("offset", Config::Vector(Eigen::Vector2d(1, 2), At(6, 9))),
            "t.yaml:6:9: 'offset' in robot 'r' config must have 3 numbers, got 2");
  Config list = Config::List({Config::Int(1, At(7, 14)), Config::String("x", At(7, 17))}, At(7, 13));
  EXPECT_EQ(with("offset", list), "t.yaml:7:17: 'offset' in robot 'r' config[1] must be a number, got string \"x\"");
  EXPECT_EQ(with("workspaces", Config::Vector(Eigen::Vector2d(1, 2), At(8, 13))),
            "t.yaml:8:13: 'workspaces' in robot 'r' config[0] must be a list of numbers, got number");
  EXPECT_EQ(with("enabled", Config::String("yes", At(9, 10))),
            "t.yaml:9:10: 'enabled' in robot 'r' config must be true or false, got string \"yes\"");
}

TEST(ParameterSchema, RequiredParametersMustBeGiven) {
  ParameterSchema s;
  s.AddString("urdf", "", "the robot model").Required();
  EXPECT_EQ(ErrorOf(s, Config::Map({}, At(1, 1))),
            "t.yaml:1:1: missing required parameter 'urdf' in robot 'r' config (string, required: the robot model)");
}

TEST(ParameterSchema, ValidatesItsOwnDeclarations) {
  ParameterSchema s;
  s.AddDouble("gain", -1, "a gain").Min(0);
  EXPECT_THROW(s.Validate("p"), ContractError);
  ParameterSchema undocumented;
  undocumented.AddBool("x", true, "");
  EXPECT_THROW(undocumented.Validate("p"), ContractError);
  ParameterSchema twice;
  twice.AddBool("x", true, "doc");
  EXPECT_THROW(twice.AddBool("x", true, "doc"), ContractError);
  EXPECT_THROW(twice.AddBool("Bad-Name", true, "doc"), ContractError);
  EXPECT_NO_THROW(Example().Validate("p"));
}

TEST(Parameter, DescribesItself) {
  const ParameterSchema s = Example();
  EXPECT_EQ(s.Find("radius")->Describe(), "double [m] in [0, inf), default 0.15");
  EXPECT_EQ(s.Find("fingers")->Describe(), "int in [1, 10], default 3");
  EXPECT_EQ(s.Find("contact")->Describe(), "string one of {point, patch}, default \"patch\"");
  EXPECT_EQ(s.Find("offset")->Describe(), "vector(3) [m], default [0.0, 0.0, 0.0]");
}

// A schema with a list of maps, as a URDF hand declares its fingertips.
ParameterSchema WithTips() {
  ParameterSchema tip;
  tip.AddString("link", "", "the fingertip's link").Required();
  tip.AddVector("point", Eigen::Vector3d::Zero(), "tip centre in the link frame").Unit("m").Size(3);
  tip.AddDouble("radius", 0.01, "tip radius").Unit("m").Min(1e-9);
  tip.AddString("model", "point", "contact model").Choices({"point", "patch"});
  ParameterSchema s;
  s.AddMapList("fingertips", std::move(tip), "one entry per fingertip");
  s.AddInt("fingers", 3, "number of fingers").Range(1, 10);
  return s;
}

Config Tip(Config::Entry a, int line) {
  Config m = Config::Map({}, At(line, 7));
  m.Set(a.first, a.second, At(line, 8));
  return m;
}

TEST(ParameterSchema, MapListsCheckEachEntryAndFillInItsDefaults) {
  const ParameterSchema s = WithTips();
  EXPECT_NO_THROW(s.Validate("p"));
  // Default: the empty list.
  const Config defaults = s.Apply(Config(), "robot 'r' config");
  ASSERT_TRUE(defaults.At("fingertips").IsList());
  EXPECT_EQ(defaults.At("fingertips").size(), 0u);

  Config first = Tip({"link", Config::String("index_tip", At(3, 15))}, 3);
  first.Set("radius", Config::Int(2, At(3, 40)), At(3, 32));
  Config second = Tip({"link", Config::String("thumb_tip", At(4, 15))}, 4);
  second.Set("model", Config::String("patch", At(4, 40)), At(4, 33));
  Config user = Config::Map();
  user.Set("fingertips", Config::List({first, second}, At(3, 5)));
  const Config complete = s.Apply(user, "robot 'r' config");
  const auto& tips = complete.At("fingertips").AsList();
  ASSERT_EQ(tips.size(), 2u);
  EXPECT_EQ(tips[0].Keys(), (std::vector<std::string>{"link", "point", "radius", "model"}));
  EXPECT_EQ(tips[0].GetString("link"), "index_tip");
  EXPECT_TRUE(tips[0].At("radius").type() == Config::Type::kDouble) << "integers become doubles in entries too";
  EXPECT_EQ(tips[0].GetDouble("radius"), 2.0);
  EXPECT_EQ(tips[0].GetString("model"), "point");
  EXPECT_EQ(tips[1].GetString("model"), "patch");
  EXPECT_EQ(tips[1].GetDouble("radius"), 0.01);
  EXPECT_EQ(tips[1].GetVector("point"), Eigen::Vector3d::Zero());
  // Entries keep their locations, for the plugin's own messages.
  EXPECT_EQ(tips[1].location().line, 4);
  EXPECT_EQ(tips[1].At("link").location().column, 15);
}

TEST(ParameterSchema, MapListsRejectBadEntriesAtTheirLocation) {
  const ParameterSchema s = WithTips();
  auto with = [&](Config entry) {
    Config user = Config::Map();
    user.Set("fingertips", Config::List({Tip({"link", Config::String("a", At(2, 15))}, 2), std::move(entry)}, At(2, 5)));
    return ErrorOf(s, user);
  };
  Config unknown = Tip({"link", Config::String("b", At(3, 15))}, 3);
  unknown.Set("radus", Config::Double(0.1, At(3, 30)), At(3, 23));
  EXPECT_EQ(with(unknown),
            "t.yaml:3:23: unknown key 'radus' in 'fingertips[1]' in robot 'r' config; did you mean 'radius'? "
            "Valid keys: link, point, radius, model");
  EXPECT_EQ(with(Tip({"radius", Config::Double(0.1, At(3, 30))}, 3)),
            "t.yaml:3:7: missing required parameter 'link' in 'fingertips[1]' in robot 'r' config (string, "
            "required: the fingertip's link)");
  Config negative = Tip({"link", Config::String("b", At(3, 15))}, 3);
  negative.Set("radius", Config::Double(-1, At(3, 30)), At(3, 23));
  EXPECT_EQ(with(negative),
            "t.yaml:3:30: 'radius' in 'fingertips[1]' in robot 'r' config = -1 is out of range: it must be in "
            "[1e-09, inf) m");
  Config typed = Tip({"link", Config::Int(5, At(3, 15))}, 3);
  EXPECT_EQ(with(typed),
            "t.yaml:3:15: 'link' in 'fingertips[1]' in robot 'r' config must be a string, got integer 5");
  Config model = Tip({"link", Config::String("b", At(3, 15))}, 3);
  model.Set("model", Config::String("pach", At(3, 30)), At(3, 23));
  EXPECT_EQ(with(model),
            "t.yaml:3:30: 'model' in 'fingertips[1]' in robot 'r' config = \"pach\" is not one of point, patch; "
            "did you mean 'patch'?");
  EXPECT_EQ(with(Config::Int(7, At(3, 7))),
            "t.yaml:3:7: 'fingertips[1]' in robot 'r' config must be a map with keys {link, point, radius, model}, "
            "got integer 7");
  Config user = Config::Map();
  user.Set("fingertips", Config::String("tip", At(2, 15)));
  EXPECT_EQ(ErrorOf(s, user),
            "t.yaml:2:15: 'fingertips' in robot 'r' config must be a list of maps with keys {link, point, radius, "
            "model}, got string \"tip\"");
}

TEST(ParameterSchema, MapListsValidateTheirEntrySchema) {
  ParameterSchema bad_entry;
  bad_entry.AddDouble("radius", -1, "tip radius").Min(0);
  ParameterSchema s;
  s.AddMapList("tips", std::move(bad_entry), "tips");
  try {
    s.Validate("p");
    ADD_FAILURE() << "an entry default out of its range was accepted";
  } catch (const ContractError& e) {
    EXPECT_NE(std::string(e.what()).find("the entries of parameter 'tips'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'radius'"), std::string::npos) << e.what();
  }
  ParameterSchema no_keys;
  no_keys.AddMapList("tips", ParameterSchema(), "tips");
  EXPECT_THROW(no_keys.Validate("p"), ContractError);
  Parameter without_entry;
  without_entry.name = "tips";
  without_entry.type = ParameterType::kMapList;
  without_entry.default_value = Config::List();
  without_entry.doc = "tips";
  ParameterSchema missing;
  missing.Add(without_entry);
  EXPECT_THROW(missing.Validate("p"), ContractError);
  EXPECT_STREQ(ParameterTypeName(ParameterType::kMapList), "map list");
}

TEST(Parameter, MapListsDescribeTheirEntryKeys) {
  EXPECT_EQ(WithTips().Find("fingertips")->Describe(),
            "map list of {link: string, required; point: vector(3) [m], default [0.0, 0.0, 0.0]; radius: double [m] "
            "in [1e-09, inf), default 0.01; model: string one of {point, patch}, default \"point\"}, default []");
}

}  // namespace
}  // namespace dexplan
