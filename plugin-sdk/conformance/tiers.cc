#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.h"
#include "tier_support.h"
#include "dexplan/sdk/mechanics.h"
#include "mechanics_cases.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "threads_probes.h"

namespace dexplan::conformance {

namespace {

// A value of the wrong type for a parameter.
Config WrongType(const Parameter& p) {
  switch (p.type) {
    case ParameterType::kBool: return Config::String("not a bool");
    case ParameterType::kInt: return Config::Double(0.5);
    case ParameterType::kDouble: return Config::String("not a number");
    case ParameterType::kString: return Config::List({Config::Int(1)});
    case ParameterType::kVector: return Config::String("not a list");
    case ParameterType::kVectorList: return Config::List({Config::Double(1.0)});
    case ParameterType::kStringList: return Config::Int(1);
    case ParameterType::kMapList: return Config::List({Config::Int(1)});
  }
  return Config();
}

// Values just outside a parameter's range (none when unbounded).
std::vector<Config> OutOfRange(const Parameter& p) {
  std::vector<Config> out;
  auto number = [&](double v) {
    if (p.type == ParameterType::kInt) {
      if (v > 9e18 || v < -9e18) return;
      out.push_back(Config::Int(static_cast<std::int64_t>(v)));
    } else {
      out.push_back(Config::Double(v));
    }
  };
  const bool scalar = p.type == ParameterType::kInt || p.type == ParameterType::kDouble;
  if (scalar) {
    if (std::isfinite(p.minimum)) number(p.type == ParameterType::kInt ? std::floor(p.minimum) - 1 : p.minimum - 1.0 - std::abs(p.minimum));
    if (std::isfinite(p.maximum)) number(p.type == ParameterType::kInt ? std::ceil(p.maximum) + 1 : p.maximum + 1.0 + std::abs(p.maximum));
  }
  if (p.type == ParameterType::kString && !p.choices.empty()) out.push_back(Config::String("not_one_of_the_choices"));
  if (p.type == ParameterType::kVector && p.size >= 0) {
    out.push_back(Config::Vector(Eigen::VectorXd::Zero(p.size + 1)));
  }
  if (p.type == ParameterType::kMapList) {
    // An entry with a key its schema does not declare.
    Config entry = Config::Map();
    entry.Set("dexplan_conformance_unknown_key", Config::Int(1));
    out.push_back(Config::List({entry}));
  }
  return out;
}

// The parameters without a default.
std::vector<std::string> RequiredNames(const ParameterSchema& schema) {
  std::vector<std::string> names;
  for (const auto& p : schema.parameters()) {
    if (p.IsRequired()) names.push_back(p.name);
  }
  return names;
}

// The checked config as a map to add keys to (the --config file's, or an empty map).
Config BaseConfig() {
  return CheckedConfig().IsMap() ? CheckedConfig() : Config::Map();
}

// A call that must be rejected before Configure, per interface.
void CallBeforeConfigure(Plugin& plugin) {
  if (auto* robot = dynamic_cast<Robot*>(&plugin)) {
    robot->NumFingers();
  } else if (auto* mechanics = dynamic_cast<Mechanics*>(&plugin)) {
    mechanics->CheckStep(MechanicsQuery{}, ObjectProperties{});
  } else if (auto* task = dynamic_cast<Task*>(&plugin)) {
    task->ModeProbabilities(1, -1);
  } else if (auto* optimizer = dynamic_cast<Optimizer*>(&plugin)) {
    optimizer->Optimize(OptimizationProblem{}, Deadline::Never());
  }
}

bool ChecksForces(const Mechanics& mechanics) {
  bool checks = true;
  ExpectNoError([&] { checks = mechanics.GetCapabilities().checks_forces; }, "GetCapabilities");
  return checks;
}

MechanicsResult RunCase(const Mechanics& mechanics, const MechanicsCase& c) {
  return c.call == MechanicsCase::Call::kStep ? mechanics.CheckStep(c.query, c.object)
                                              : mechanics.CheckRelocation(c.query, c.object);
}

// Runs a case; an error is reported as a failure (and false returned).
bool RunCaseReporting(const Mechanics& mechanics, const MechanicsCase& c, MechanicsResult& result) {
  bool ok = false;
  ExpectNoError(
      [&] {
        result = RunCase(mechanics, c);
        ok = true;
      },
      "case '" + c.name + "' (" + c.description + "), " + c.CallName());
  return ok;
}

}  // namespace

void RegisterLoadTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  const std::string suite = "Load/" + plugin.id;
  const std::string id = plugin.id;
  Register(suite, "Handshake", [library, id] {
    const PluginInfo* info = library->Find(id);
    ASSERT_NE(info, nullptr);
    EXPECT_TRUE(IsValidPluginId(info->id)) << "id '" << info->id << "' is not [a-z][a-z0-9_]*";
    EXPECT_FALSE(info->kind.empty());
    EXPECT_EQ(info->interface_name, InterfaceNameOfKind(info->kind));
    EXPECT_FALSE(info->version.empty()) << "the plugin version string is empty";
    EXPECT_FALSE(info->class_name.empty());
  });
  Register(suite, "IdentifiesItself", [library, id] {
    ExpectNoError(
        [&] {
          auto object = library->Create(id);
          ASSERT_NE(object, nullptr);
          EXPECT_EQ(object->plugin_id(), id);
          EXPECT_EQ(object->interface_name(), library->Find(id)->interface_name);
        },
        "creating '" + id + "'");
  });
}

void RegisterLifecycleTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  const std::string suite = "Lifecycle/" + plugin.id;
  const std::string id = plugin.id;

  Register(suite, "CreateDestroy100Times", [library, id] {
    for (int i = 0; i < 100; ++i) {
      ExpectNoError([&] { auto object = library->Create(id); ASSERT_NE(object, nullptr); }, "create #" + std::to_string(i));
      if (testing::Test::HasFailure()) return;
    }
  });

  Register(suite, "SchemaIsDocumentedAndConsistent", [library, id] {
    ExpectNoError(
        [&] {
          auto a = library->Create(id);
          auto b = library->Create(id);
          a->Schema().Validate(a->Describe());
          EXPECT_EQ(a->Schema().Names(), b->Schema().Names()) << "two objects declare different parameters";
          for (const auto& p : a->Schema().parameters()) {
            const bool numeric = p.type == ParameterType::kInt || p.type == ParameterType::kDouble ||
                                 p.type == ParameterType::kVector || p.type == ParameterType::kVectorList;
            if (numeric) {
              EXPECT_FALSE(p.unit.empty()) << "numeric parameter '" << p.name << "' has no unit (use \"1\" for none)";
            }
          }
        },
        "declaring the parameters");
  });

  Register(suite, "ConfiguresWithDefaults", [library, id] {
    // A plugin with required parameters (a file to read, say) cannot configure with its defaults: it must refuse
    // them with a config error naming each missing parameter, and is then checked with the --config file's values.
    const std::vector<std::string> required = RequiredNames(library->Create(id)->Schema());
    if (!required.empty()) {
      auto object = library->Create(id);
      try {
        object->Configure(Config());
        ADD_FAILURE() << "Configure with every default was accepted without the required parameter(s) "
                      << JoinNames(required);
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("'" + required.front() + "'"), std::string::npos)
            << "the message does not name the missing required parameter '" << required.front() << "': "
            << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "Configure with every default (required: " << JoinNames(required) << ") gave a "
                      << typeid(e).name() << ": " << e.what();
      }
      if (CheckedConfig().IsNull()) {
        GTEST_SKIP() << "the plugin requires " << JoinNames(required)
                     << ": give a config with --config FILE to check the rest";
      }
    }
    const Config config = required.empty() ? Config() : CheckedConfig();
    ExpectNoError(
        [&] {
          auto object = library->Create(id);
          object->Configure(config);
          EXPECT_TRUE(object->IsConfigured());
          for (const auto& p : object->Schema().parameters()) {
            EXPECT_TRUE(object->config().Has(p.name)) << "the configured config lacks '" << p.name << "'";
          }
          ExpectError([&] { object->Configure(config); }, {ErrorKind::kContract}, "configuring twice");
        },
        required.empty() ? "Configure with every default" : "Configure with " + CheckedConfigDescription());
  });

  Register(suite, "RejectsUnknownKeys", [library, id] {
    auto object = library->Create(id);
    Config config = BaseConfig();
    config.Set("dexplan_conformance_unknown_key", Config::Int(1));
    ExpectError([&] { object->Configure(config); }, {ErrorKind::kConfig}, "an unknown key");
    const auto names = library->Create(id)->Schema().Names();
    if (!names.empty()) {
      // A one-letter slip of a real parameter must be rejected and answered with the real name.
      auto second = library->Create(id);
      std::string slip = names.front();
      slip.insert(slip.begin() + 1, 'x');
      Config misspelled = Config::Map();
      misspelled.Set(slip, second->Schema().parameters().front().default_value.IsNull()
                               ? Config::Int(1)
                               : second->Schema().parameters().front().default_value);
      try {
        second->Configure(misspelled);
        ADD_FAILURE() << "the misspelled key '" << slip << "' was accepted";
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("'" + names.front() + "'"), std::string::npos)
            << "the message does not suggest '" << names.front() << "': " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "the misspelled key '" << slip << "' gave a " << typeid(e).name() << ": " << e.what();
      }
    }
  });

  Register(suite, "RejectsBadValues", [library, id] {
    const auto schema_owner = library->Create(id);
    for (const auto& p : schema_owner->Schema().parameters()) {
      std::vector<Config> bad = OutOfRange(p);
      bad.insert(bad.begin(), WrongType(p));
      for (const auto& value : bad) {
        auto object = library->Create(id);
        Config config = BaseConfig();
        config.Set(p.name, value);
        ExpectError([&] { object->Configure(config); }, {ErrorKind::kConfig},
                    "parameter '" + p.name + "' = " + value.ToString());
      }
    }
  });

  Register(suite, "RejectsCallsBeforeConfigure", [library, id] {
    auto object = library->Create(id);
    ExpectError([&] { CallBeforeConfigure(*object); }, {ErrorKind::kContract}, "a call before Configure");
  });
}

void RegisterMechanicsTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  if (plugin.kind != "mechanics") return;
  const std::string suite = "Mechanics/" + plugin.id;
  const std::string id = plugin.id;
  const auto cases = std::make_shared<const std::vector<MechanicsCase>>(CanonicalMechanicsCases());
  const auto unusual = std::make_shared<const std::vector<MechanicsCase>>(UnusualMechanicsCases());

  // One test per canonical case: the verdict it requires, a sound result, the same result on repeat.
  for (std::size_t k = 0; k < cases->size(); ++k) {
    Register(suite, "Case_" + (*cases)[k].name, [library, id, cases, k] {
      const MechanicsCase& c = (*cases)[k];
      const auto mechanics = Configured<Mechanics>(library, id);
      if (!mechanics) return;
      const bool checks_forces = ChecksForces(*mechanics);
      MechanicsResult first, second;
      if (!RunCaseReporting(*mechanics, c, first)) return;
      for (const std::string& problem : CheckMechanicsResult(c, first, checks_forces)) ADD_FAILURE() << problem;
      if (!RunCaseReporting(*mechanics, c, second)) return;
      const std::string changes = CompareMechanicsResults(first, second);
      EXPECT_TRUE(changes.empty()) << "case '" << c.name << "', " << c.CallName()
                                   << ": a repeated call gave another result: " << changes;
    });
  }

  // Results depend on the query only: not on the calls before it, nor on the object answering.
  Register(suite, "ResultsDependOnTheQueryOnly", [library, id, cases, unusual] {
    const auto a = Configured<Mechanics>(library, id);
    const auto b = Configured<Mechanics>(library, id);
    if (!a || !b) return;
    std::vector<MechanicsCase> all = *cases;
    for (const auto& c : *unusual) all.push_back(c);
    std::vector<MechanicsResult> forward(all.size());
    std::vector<bool> answered(all.size(), false);
    for (std::size_t k = 0; k < all.size(); ++k) {
      try {
        forward[k] = RunCase(*a, all[k]);
        answered[k] = true;
      } catch (const Error&) {
        // Unusual queries may be refused; that is checked elsewhere.
      } catch (...) {
      }
    }
    for (std::size_t j = all.size(); j-- > 0;) {
      if (!answered[j]) continue;
      for (const Mechanics* m : {a.get(), b.get()}) {
        MechanicsResult again;
        if (!RunCaseReporting(*m, all[j], again)) return;
        const std::string changes = CompareMechanicsResults(forward[j], again);
        EXPECT_TRUE(changes.empty()) << "case '" << all[j].name << "', " << all[j].CallName() << ", asked again "
                                     << (m == a.get() ? "after other queries" : "of a second object") << ": "
                                     << changes;
      }
    }
  });

  // Bad inputs are contract errors, from both methods.
  Register(suite, "RejectsBadInputs", [library, id] {
    const auto mechanics = Configured<Mechanics>(library, id);
    if (!mechanics) return;
    MechanicsQuery good;
    for (const double x : {0.5, -0.5}) good.environment_contacts.emplace_back(Vector3(x, 0.5, -0.5), Vector3::UnitZ());
    good.environment_mode = ContactMode::AllSticking(2);
    good.robot_contacts = {ContactPoint(Vector3(0, 0, 0.5), -Vector3::UnitZ())};
    const ObjectProperties object;
    auto both = [&](const MechanicsQuery& q, const std::string& what) {
      ExpectError([&] { mechanics->CheckStep(q, object); }, {ErrorKind::kContract}, "CheckStep with " + what);
      ExpectError([&] { mechanics->CheckRelocation(q, object); }, {ErrorKind::kContract},
                  "CheckRelocation with " + what);
    };
    MechanicsQuery q = good;
    q.environment_mode = ContactMode::AllSticking(3);
    both(q, "a contact mode of 3 entries for 2 environment contacts");
    q = good;
    q.environment_mode.sliding.resize(1);
    ExpectError([&] { mechanics->CheckStep(q, object); }, {ErrorKind::kContract},
                "CheckStep with 1 sliding direction for 2 environment contacts");
    q = good;
    q.environment_contacts[1].normal = Vector3(0, 0, 2);
    both(q, "an environment contact with a non-unit normal");
    q = good;
    q.robot_contacts[0].normal = Vector3(0, 0.5, 0);
    both(q, "a robot contact with a non-unit normal");
    q = good;
    q.object_twist[2] = std::numeric_limits<double>::quiet_NaN();
    ExpectError([&] { mechanics->CheckStep(q, object); }, {ErrorKind::kContract}, "CheckStep with a NaN twist");
    q = good;
    q.object_pose.orientation.coeffs() << 0, 0, 0, 2;
    both(q, "a non-unit quaternion in the object pose");
  });

  // Valid but unusual queries: a sound result or a dexplan error, never a foreign exception or a contract
  // violation.
  Register(suite, "UnusualQueriesGiveSoundResultsOrDexplanErrors", [library, id, unusual] {
    const auto mechanics = Configured<Mechanics>(library, id);
    if (!mechanics) return;
    const bool checks_forces = ChecksForces(*mechanics);
    for (const MechanicsCase& c : *unusual) {
      const std::string what = "case '" + c.name + "' (" + c.description + "), " + c.CallName();
      MechanicsResult result;
      const bool answered = RunGuarded([&] { result = RunCase(*mechanics, c); }, what, [&](const Error& e) {
        if (e.kind() == ErrorKind::kContract) {
          ADD_FAILURE() << what << ": a valid query ended in a contract violation: " << e.what();
        }
      });
      if (!answered) continue;
      for (const std::string& problem : CheckMechanicsResult(c, result, checks_forces, false)) ADD_FAILURE() << problem;
    }
  });
}

std::vector<Probe<Mechanics>> MechanicsProbes() {
  std::vector<Probe<Mechanics>> probes;
  auto add = [&](const MechanicsCase& c, const std::string& how) {
    probes.push_back({"case '" + c.name + "' (" + c.description + "), " + c.CallName() + how,
                      [c](const Mechanics& mechanics) { return MechanicsResultText(RunCase(mechanics, c)); }});
  };
  for (MechanicsCase c : CanonicalMechanicsCases()) {
    add(c, "");
    c.query.need_forces = false;
    add(c, " without forces");
  }
  for (const MechanicsCase& c : UnusualMechanicsCases()) add(c, "");
  return probes;
}

}  // namespace dexplan::conformance
