#include "dexplan/search/options.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dexplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Config Vec(const Vector3& v) { return Config::Vector(Eigen::VectorXd(v)); }
Vector3 Vec3(const Config& c) {
  const Eigen::VectorXd v = c.AsVector();
  return Vector3(v[0], v[1], v[2]);
}

// The table is built from small declarations: which section, the parameter, and the field's setter and getter.
class TableBuilder {
 public:
  explicit TableBuilder(std::vector<SearchOption>& table) : table_(table) {}

  SearchOption& Int(const char* section, const char* name, double lo, double hi, const char* doc,
                    std::function<void(std::int64_t, SearchOptions&)> set,
                    std::function<std::int64_t(const SearchOptions&)> get) {
    SearchOption& o = Add(section, name, ParameterType::kInt, "1", lo, hi, doc);
    o.set = [set](const Config& v, SearchOptions& s) { set(v.AsInt(), s); };
    o.get = [get](const SearchOptions& s) { return Config::Int(get(s)); };
    return Finish(o);
  }

  /// `field` is a generic lambda `[](auto& s) -> auto& { return s.x.y; }`, used to set and to read the field.
  template <class Field>
  SearchOption& Double(const char* section, const char* name, const char* unit, double lo, double hi,
                       const char* doc, Field field) {
    SearchOption& o = Add(section, name, ParameterType::kDouble, unit, lo, hi, doc);
    o.set = [field](const Config& v, SearchOptions& s) { field(s) = v.AsDouble(); };
    o.get = [field](const SearchOptions& s) { return Config::Double(field(s)); };
    return Finish(o);
  }

  SearchOption& Add(const char* section, const char* name, ParameterType type, const char* unit, double lo,
                    double hi, const char* doc) {
    SearchOption o;
    o.section = section;
    o.parameter.name = name;
    o.parameter.type = type;
    o.parameter.unit = unit;
    o.parameter.minimum = lo;
    o.parameter.maximum = hi;
    o.parameter.doc = doc;
    table_.push_back(std::move(o));
    return table_.back();
  }

  // The default is what a default SearchOptions holds: the struct's initialisers are the one source of defaults.
  SearchOption& Finish(SearchOption& o) {
    o.parameter.default_value = o.get(SearchOptions{});
    return o;
  }

 private:
  std::vector<SearchOption>& table_;
};

std::vector<SearchOption> BuildTable() {
  std::vector<SearchOption> table;
  TableBuilder b(table);
  b.Int("", "seed", 0, 9.2e18, "the seed of the run's one random generator (the world's surface-point sampling has a stream of its own)",
        [](std::int64_t v, SearchOptions& s) { s.seed = static_cast<std::uint64_t>(v); },
        [](const SearchOptions& s) { return static_cast<std::int64_t>(s.seed); });
  b.Double("", "time_budget_s", "s", 1e-3, 1e6, "wall-clock budget of the search; it returns the best plan found by then",
           [](auto& s) -> auto& { return s.time_budget_s; });

  b.Int("", "threads", 0, 256,
        "parallel search workers, each from its own seed derived from seed; the same seed and threads give the same "
        "plan (0: the environment variable DEXPLAN_THREADS where it is set, else one per core of the machine)",
        [](std::int64_t v, SearchOptions& s) { s.threads = static_cast<int>(v); },
        [](const SearchOptions& s) { return static_cast<std::int64_t>(s.threads); });
  {
    SearchOption& o = b.Add("", "anytime", ParameterType::kBool, "", -kInf, kInf,
                            "with several workers, return the first plan any of them finishes: sooner, but not "
                            "reproducible (false: the plan a fixed rule picks, the same on every run)");
    o.set = [](const Config& v, SearchOptions& s) { s.anytime = v.AsBool(); };
    o.get = [](const SearchOptions& s) { return Config::Bool(s.anytime); };
    b.Finish(o);
  }

  b.Int("", "restart_checks", 0, 1e12,
        "a search with no plan that has gone this many feasibility checks, and as many as it took to get there, "
        "without coming closer (a pose closer by a tenth of the goal threshold, a new path to the goal region, more "
        "of a path held by Level 2) starts again from a new tree and seed, the least doubling at each restart (0: "
        "never)",
        [](std::int64_t v, SearchOptions& s) { s.restart_checks = static_cast<std::uint64_t>(v); },
        [](const SearchOptions& s) { return static_cast<std::int64_t>(s.restart_checks); });

  b.Int("rrt", "max_samples", 1, 1e7, "RRT samples per expansion (one Level-1 rollout)",
        [](std::int64_t v, SearchOptions& s) { s.rrt.max_samples = static_cast<int>(v); },
        [](const SearchOptions& s) { return static_cast<std::int64_t>(s.rrt.max_samples); });
  b.Double("rrt", "goal_bias", "1", 0.0, 1.0, "probability of sampling the goal",
           [](auto& s) -> auto& { return s.rrt.goal_bias; });
  b.Double("rrt", "goal_threshold", "metric", 0.0, kInf,
           "the goal is reached when the pose distance to it is at most this",
           [](auto& s) -> auto& { return s.rrt.goal_threshold; });
  b.Double("rrt", "extend_translation", "length", 1e-9, kInf, "longest translation of one extension",
           [](auto& s) -> auto& { return s.rrt.extend_translation; });
  {
    SearchOption& o = b.Add("rrt", "extend_rotation_deg", ParameterType::kDouble, "deg", 1e-9, 360.0,
                            "largest rotation of one extension");
    o.set = [](const Config& v, SearchOptions& s) { s.rrt.extend_rotation = v.AsDouble() * M_PI / 180.0; };
    // Degrees to 12 significant digits: the radians of 120 degrees read back as 120, not 119.99999999999999.
    o.get = [](const SearchOptions& s) {
      const double deg = s.rrt.extend_rotation * 180.0 / M_PI;
      std::ostringstream text;
      text.precision(12);
      text << deg;
      return Config::Double(std::stod(text.str()));
    };
    b.Finish(o);
  }
  b.Double("rrt", "translation_weight", "1/length", 0.0, kInf,
           "the pose distance is translation_weight * |dp| + rotation_weight * angle (the two cannot both be 0)",
           [](auto& s) -> auto& { return s.rrt.motion.translation_weight; });
  b.Double("rrt", "rotation_weight", "1/rad", 0.0, kInf, "the pose distance's weight on the rotation angle (see translation_weight)",
           [](auto& s) -> auto& { return s.rrt.motion.rotation_weight; });
  {
    SearchOption& o = b.Add("rrt", "bounds", ParameterType::kVector, "length", -kInf, kInf,
                            "sampling box for positions");
    o.fields.AddVector("lower", Eigen::VectorXd::Zero(3), "the box's lowest corner").Size(3).Required();
    o.fields.AddVector("upper", Eigen::VectorXd::Zero(3), "the box's highest corner").Size(3).Required();
    o.default_doc =
        "the box spanned by start and goal, grown on every side by half their distance, at least 50 contact "
        "thresholds (1 at the default threshold)";
    o.set = [](const Config& v, SearchOptions& s) {
      const Vector3 lower = Vec3(v.At("lower"));
      const Vector3 upper = Vec3(v.At("upper"));
      for (int i = 0; i < 3; ++i) {
        if (lower[i] > upper[i]) {
          std::ostringstream m;
          m << "search.rrt.bounds: lower[" << i << "] = " << lower[i] << " is above upper[" << i << "] = " << upper[i];
          throw ConfigError(v.At("lower").location(), m.str());
        }
      }
      s.rrt.bounds_lower = lower;
      s.rrt.bounds_upper = upper;
    };
    o.get = [](const SearchOptions& s) {
      return Config::Map({{"lower", Vec(s.rrt.bounds_lower)}, {"upper", Vec(s.rrt.bounds_upper)}});
    };
  }
  {
    SearchOption& o = b.Add("rrt", "rotation_axis", ParameterType::kVector, "1", -kInf, kInf,
                            "sample rotations about this axis only");
    o.parameter.size = 3;
    o.default_doc = "none: rotations uniform on SO(3)";
    o.set = [](const Config& v, SearchOptions& s) {
      const Vector3 axis = Vec3(v);
      if (axis.norm() < 1e-9) throw ConfigError(v.location(), "'rotation_axis' must not be zero");
      s.rrt.rotation_axis = axis.normalized();
    };
    o.get = [](const SearchOptions& s) { return s.rrt.rotation_axis ? Vec(*s.rrt.rotation_axis) : Config(); };
  }
  {
    SearchOption& o = b.Add("rrt", "feasibility", ParameterType::kString, "", -kInf, kInf,
                            "EXTEND-FEASIBILITY-CHECK option of appendix III: any feasible robot contacts per step; the "
                            "contacts kept along the tree (relocating only at nodes); or any contacts preferring the "
                            "held ones and those a valid relocation reaches from them, so that a path's contacts chain "
                            "into a Level-2 plan (a new timestep where they change)");
    const std::vector<ContactFeasibility> all = {ContactFeasibility::kAnyContacts, ContactFeasibility::kKeepContacts,
                                                 ContactFeasibility::kChainContacts};
    for (ContactFeasibility f : all) o.parameter.choices.push_back(ContactFeasibilityName(f));
    o.set = [all](const Config& v, SearchOptions& s) {
      for (ContactFeasibility f : all) {
        if (v.AsString() == ContactFeasibilityName(f)) s.rrt.feasibility = f;
      }
    };
    o.get = [](const SearchOptions& s) { return Config::String(ContactFeasibilityName(s.rrt.feasibility)); };
    b.Finish(o);
  }
  b.Double("rrt", "refine_distance", "metric", 0.0, kInf,
           "spacing of the trajectory handed to Level 2 (0: Level-1 states only)",
           [](auto& s) -> auto& { return s.level1.refine_distance; });

  b.Double("mcts", "eta1", "1", 0.0, kInf, "exploration rate of Level 1",
           [](auto& s) -> auto& { return s.level1.eta; });
  b.Double("mcts", "eta2", "1", 0.0, kInf, "exploration rate of Level 2",
           [](auto& s) -> auto& { return s.level1.level2.eta; });
  auto iterations = [&](const char* name, const char* doc, int Level1Options::*field) {
    b.Int("mcts", name, 1, 1e9, doc,
          [field](std::int64_t v, SearchOptions& s) { s.level1.*field = static_cast<int>(v); },
          [field](const SearchOptions& s) { return static_cast<std::int64_t>(s.level1.*field); });
  };
  iterations("level1_first_iterations", "Level-1 iterations before the first commit", &Level1Options::first_iterations);
  iterations("level1_iterations", "Level-1 iterations before each later commit",
             &Level1Options::iterations);
  iterations("level2_first_iterations", "Level-2 iterations before the first commit, inside each evaluation",
             &Level1Options::level2_first_iterations);
  iterations("level2_iterations", "Level-2 iterations before each later commit, inside each evaluation",
             &Level1Options::level2_iterations);
  iterations("final_level2_first_iterations", "Level-2 iterations before the first commit, for the final plan",
             &Level1Options::final_level2_first_iterations);
  iterations("final_level2_iterations", "Level-2 iterations before each later commit, for the final plan",
             &Level1Options::final_level2_iterations);
  return table;
}

}  // namespace

std::string SearchOption::Key() const { return section.empty() ? parameter.name : section + "." + parameter.name; }

std::string SearchOption::TypeText() const {
  if (!fields.empty()) {
    std::string s = "map {";
    for (std::size_t i = 0; i < fields.parameters().size(); ++i) {
      const Parameter& f = fields.parameters()[i];
      s += (i > 0 ? ", " : "") + f.name + ": " + ParameterTypeName(f.type) +
           (f.size >= 0 ? "(" + std::to_string(f.size) + ")" : "");
    }
    return s + "}" + (parameter.unit.empty() ? "" : " [" + parameter.unit + "]");
  }
  // The parameter's own description, without its default.
  Parameter p = parameter;
  p.default_value = Config::Bool(false);
  const std::string d = p.Describe();
  return d.substr(0, d.rfind(", default "));
}

std::string SearchOption::DefaultText() const {
  return parameter.default_value.IsNull() ? default_doc : parameter.default_value.ToString();
}

std::string SearchOption::Describe() const { return TypeText() + ", default " + DefaultText(); }

const std::vector<SearchOption>& SearchOptionTable() {
  static const std::vector<SearchOption> table = BuildTable();
  return table;
}

void SetDefaultBounds(RrtOptions& rrt, const Pose& start, const Pose& goal, double length_unit) {
  const Vector3 lo = start.position.cwiseMin(goal.position);
  const Vector3 hi = start.position.cwiseMax(goal.position);
  const double margin = std::max(length_unit, 0.5 * (hi - lo).norm());
  rrt.bounds_lower = lo - Vector3::Constant(margin);
  rrt.bounds_upper = hi + Vector3::Constant(margin);
}

Config SearchOptionsToConfig(const SearchOptions& options) {
  Config root = Config::Map();
  for (const SearchOption& o : SearchOptionTable()) {
    const Config value = o.get(options);
    if (value.IsNull()) continue;
    if (o.section.empty()) {
      root.Set(o.parameter.name, value);
      continue;
    }
    Config section = root.Has(o.section) ? root.At(o.section) : Config::Map();
    section.Set(o.parameter.name, value);
    root.Set(o.section, section);
  }
  return root;
}

std::string SearchOptionsMarkdown() {
  auto cell = [](const std::string& s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string text = "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const SearchOption& o : SearchOptionTable()) {
    const Config& d = o.parameter.default_value;
    const std::string def = d.IsNull() ? o.default_doc : "`" + (d.IsString() ? d.AsString() : d.ToString()) + "`";
    text += "| `" + o.Key() + "` | " + cell(o.TypeText()) + " | " + cell(def) + " | " + cell(o.parameter.doc) + " |\n";
  }
  return text;
}

}  // namespace dexplan
