// The task tier: a task's features, rewards, action probabilities, weights and value estimates on fixed sample
// paths and arguments, checked against the ranges the Task interface declares.
#include <cmath>
#include <iomanip>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "conformance.h"
#include "dexplan/sdk/task.h"
#include "threads_probes.h"
#include "tier_support.h"

namespace dexplan::conformance {

namespace {

// --- sample paths ---------------------------------------------------------------------------------------------

struct SamplePath {
  std::string name;
  std::string description;
  PathSummary path;
  std::string Text() const { return "path '" + name + "' (" + description + ")"; }
};

Pose At(double x, double y, double z, double angle = 0.0, const Vector3& axis = Vector3::UnitZ()) {
  return Pose(Vector3(x, y, z), Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())));
}

// Points on the faces of the unit cube around the origin (a 3 x 3 grid per face), normals into the cube: the
// object's surface points, by index.
std::vector<ContactPoint> CubeSurface() {
  std::vector<ContactPoint> points;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-0.5, 0.5}) {
      for (const double u : {-0.3, 0.0, 0.3}) {
        for (const double v : {-0.3, 0.0, 0.3}) {
          Vector3 p;
          p[axis] = side;
          p[(axis + 1) % 3] = u;
          p[(axis + 2) % 3] = v;
          Vector3 normal = Vector3::Zero();
          normal[axis] = side < 0 ? 1.0 : -1.0;
          points.emplace_back(p, normal);
        }
      }
    }
  }
  return points;
}

// The environment contacts of a cube on a table (4 bottom corners), tipped onto an edge (2), or lifted (none).
std::vector<ContactPoint> TableContacts(int corners) {
  std::vector<ContactPoint> contacts;
  const double xs[] = {0.5, 0.5, -0.5, -0.5};
  const double ys[] = {-0.5, 0.5, -0.5, 0.5};
  for (int i = 0; i < corners; ++i) contacts.emplace_back(Vector3(xs[i], ys[i], -0.5), Vector3::UnitZ());
  return contacts;
}

PathSummary Path(const std::vector<Pose>& poses, int fingers) {
  PathSummary path;
  path.object_poses = poses;
  for (std::size_t t = 0; t < poses.size(); ++t) path.environment_contacts.push_back(TableContacts(4));
  path.start = poses.front();
  path.goal = poses.back();
  path.num_fingers = fingers;
  path.last_feasible_timestep = static_cast<int>(poses.size()) - 1;
  return path;
}

// Adds a placement from `timestep` on: surface point per finger (-1 for none).
void Place(PathSummary& path, int timestep, const std::vector<int>& points) {
  static const std::vector<ContactPoint> surface = CubeSurface();
  ContactPlacement placement;
  placement.timestep = timestep;
  placement.surface_points = points;
  placement.contacts = RobotContacts(points.size());
  for (std::size_t f = 0; f < points.size(); ++f) {
    if (points[f] >= 0) placement.contacts.fingers[f] = surface[static_cast<std::size_t>(points[f])];
  }
  path.robot_path.push_back(std::move(placement));
}

std::vector<SamplePath> SamplePaths() {
  std::vector<SamplePath> samples;

  samples.push_back({"single_pose", "one pose, the start is the goal, no finger placed", Path({At(0, 0, 0.5)}, 2)});

  std::vector<Pose> push;
  for (int t = 0; t <= 11; ++t) push.push_back(At(0.1 * t, 0, 0.5, t >= 9 ? 0.2 * (t - 8) : 0.0, Vector3::UnitY()));
  PathSummary level1 = Path(push, 2);
  for (std::size_t t = 9; t < push.size(); ++t) level1.environment_contacts[t] = TableContacts(t < 11 ? 2 : 0);
  samples.push_back({"push_then_pivot", "12 poses pushed along x, then pivoted about an edge and lifted, as Level 1 "
                                        "evaluates it (no finger placements)",
                     level1});

  PathSummary level2 = level1;
  Place(level2, 0, {4, 13});
  Place(level2, 5, {4, 22});
  Place(level2, 9, {-1, 22});
  level2.last_feasible_timestep = 11;
  samples.push_back({"push_with_relocations", "the same 12 poses with 2 fingers: placed, one relocated at step 5, one "
                                              "lifted at step 9",
                     level2});

  std::vector<Pose> loop;
  for (int t = 0; t <= 30; ++t) {
    const double a = 2.0 * M_PI * t / 30.0;
    loop.push_back(At(0.5 * std::sin(a), 0.5 * (1.0 - std::cos(a)), 0.5, a / 4.0));
  }
  loop.back() = loop.front();
  PathSummary detour = Path(loop, 3);
  for (int t = 0; t < 30; t += 10) Place(detour, t, {t / 10, 9 + t / 10, 18 + t / 10});
  samples.push_back({"detour_back_to_start", "31 poses round a loop back to the start: the start is the goal, yet "
                                             "the object travels; 3 fingers, 3 placements",
                     detour});

  std::vector<Pose> turn;
  for (int t = 0; t <= 300; ++t) turn.push_back(At(0.001 * t, 0, 0.5, 2.0 * M_PI * t / 300.0, Vector3(0, 1, 1)));
  PathSummary inhand = Path(turn, 4);
  for (std::size_t t = 0; t < turn.size(); ++t) inhand.environment_contacts[t].clear();
  for (int t = 0; t < 300; t += 25) Place(inhand, t, {(t / 25) % 9, 9 + (t / 25) % 9, 27 + (t / 25) % 9, 45});
  inhand.translation_weight = 0.2;
  inhand.rotation_weight = 3.0;
  samples.push_back({"long_in_hand_turn", "301 poses turning a full circle in the air, 4 fingers relocated every 25 "
                                          "steps, translation weight 0.2, rotation weight 3",
                     inhand});

  PathSummary far = Path({At(1e4, -1e4, 0.5), At(1e4 + 1, -1e4, 0.5), At(1e4 + 2, -1e4, 0.5)}, 1);
  far.object_center = Vector3(0.1, 0.2, 0.3);
  Place(far, 0, {40});
  samples.push_back({"far_from_the_origin", "3 poses 14000 units from the origin, the object centre off its frame's "
                                            "origin, 1 finger",
                     far});
  return samples;
}

// --- the arguments of the other calls -------------------------------------------------------------------------

// ModeProbabilities: these numbers of modes, each with no previous mode and with the first, middle and last.
constexpr int kModeCounts[] = {1, 2, 3, 4, 6, 9, 27, 81, 243};
std::set<int> PreviousModes(int n) { return {-1, 0, n / 2, n - 1}; }
// ChildProbabilities: these numbers of children.
constexpr int kChildCounts[] = {1, 2, 3, 5, 10, 100, 1000};
// RelocationTimestepWeights: (current, last) timesteps.
constexpr std::pair<int, int> kRelocationSpans[] = {{0, 0}, {0, 1}, {0, 9}, {3, 3}, {3, 20}, {50, 52}, {0, 500}};

// ContactCandidateWeight: each placement of the sample paths as a candidate, with the call for messages.
std::vector<std::pair<std::string, ContactCandidate>> Candidates(const std::vector<SamplePath>& samples) {
  std::vector<std::pair<std::string, ContactCandidate>> out;
  for (const SamplePath& sample : samples) {
    for (const ContactPlacement& placement : sample.path.robot_path) {
      ContactCandidate candidate;
      candidate.timestep = placement.timestep;
      candidate.contacts = placement.contacts;
      candidate.environment_contacts = sample.path.environment_contacts[static_cast<std::size_t>(placement.timestep)];
      candidate.object_center = sample.path.object_center;
      out.emplace_back("ContactCandidateWeight of the placement at step " + std::to_string(placement.timestep) +
                           " of " + sample.Text(),
                       candidate);
    }
  }
  return out;
}

std::string ModeCall(int n, int previous) {
  return "ModeProbabilities(" + std::to_string(n) + ", " + std::to_string(previous) + ")";
}
std::string ChildCall(int n) { return "ChildProbabilities(" + std::to_string(n) + ")"; }
std::string RelocationCall(int current, int last) {
  return "RelocationTimestepWeights(" + std::to_string(current) + ", " + std::to_string(last) + ")";
}

// --- checking values ------------------------------------------------------------------------------------------

std::string FeaturesText(const Features& features) {
  std::string s = "{";
  for (const Feature& f : features) s += (s.size() > 1 ? ", " : "") + f.name + ": " + Fmt(f.value);
  return s + "}";
}

bool SameFeatures(const Features& a, const Features& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Bit for bit (NaN is reported elsewhere).
    if (a[i].name != b[i].name || !(a[i].value == b[i].value || (std::isnan(a[i].value) && std::isnan(b[i].value)))) {
      return false;
    }
  }
  return true;
}

void CheckFeatureValues(Failures& failures, const std::string& what, const Features& features) {
  std::set<std::string> names;
  for (const Feature& f : features) {
    if (f.name.empty()) failures.Add(what + ": a feature has no name (" + FeaturesText(features) + ")");
    if (!names.insert(f.name).second) {
      failures.Add(what + ": the feature '" + f.name + "' appears twice (" + FeaturesText(features) + ")");
    }
    if (!std::isfinite(f.value)) {
      failures.Add(what + ": the feature '" + f.name + "' = " + Fmt(f.value) +
                   "; features must be finite numbers (plan.json records them)");
    }
  }
}

bool InUnitInterval(double v) { return v >= 0.0 && v <= 1.0; }

// A distribution the search samples from: `expected` entries, finite and non-negative, summing to 1 within 1e-9
// (`normalised`) or at least not all zero.
void CheckDistribution(Failures& failures, const std::string& call, const std::vector<double>& p,
                       std::size_t expected, bool normalised) {
  const Eigen::VectorXd values = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  if (p.size() != expected) {
    failures.Add(call + " returned " + std::to_string(p.size()) + " values, not " + std::to_string(expected));
    return;
  }
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i]) || p[i] < 0.0) {
      failures.Add(call + " = " + Fmt(values) + ": entry " + std::to_string(i) + " is " + Fmt(p[i]) +
                   "; every entry must be finite and non-negative");
      return;
    }
    total += p[i];
  }
  if (normalised && std::abs(total - 1.0) > 1e-9) {
    std::ostringstream sum;
    sum << std::setprecision(17) << total;
    failures.Add(call + " = " + Fmt(values) + " sums to " + sum.str() + "; probabilities must sum to 1 (within 1e-9)");
  } else if (!(total > 0.0)) {
    failures.Add(call + " = " + Fmt(values) + ": all zero; some entry must be positive");
  }
}

// --- the tests ------------------------------------------------------------------------------------------------

void FeaturesAndRewards(const Task& task, int level) {
  const std::string features_call = "Level" + std::to_string(level) + "Features";
  const std::string reward_call = "Level" + std::to_string(level) + "Reward";
  auto features_of = [&](const PathSummary& path) {
    return level == 1 ? task.Level1Features(path) : task.Level2Features(path);
  };
  auto reward_of = [&](const Features& features) {
    return level == 1 ? task.Level1Reward(features) : task.Level2Reward(features);
  };
  Failures features(features_call + " on sample paths: named, finite, the same on repeat");
  Failures rewards(reward_call + " on sample paths: finite, in [0, 1], the same on repeat");
  for (const SamplePath& sample : SamplePaths()) {
    const std::string on = features_call + " of " + sample.Text();
    Features first, again;
    if (!Try(features, on, [&] { first = features_of(sample.path); })) continue;
    CheckFeatureValues(features, on, first);
    if (Try(features, on + ", called again", [&] { again = features_of(sample.path); }) &&
        !SameFeatures(first, again)) {
      features.Add(on + ": a repeated call gave " + FeaturesText(again) + " after " + FeaturesText(first));
    }
    const std::string call = reward_call + " of the features of " + sample.Text() + ", " + FeaturesText(first);
    double reward = 0.0, repeated = 0.0;
    if (!Try(rewards, call, [&] { reward = reward_of(first); })) continue;
    if (!std::isfinite(reward) || !InUnitInterval(reward)) {
      rewards.Add(call + " = " + Fmt(reward) + "; a reward must be finite and in [0, 1]");
    }
    if (Try(rewards, call + ", called again", [&] { repeated = reward_of(first); }) && repeated != reward &&
        !(std::isnan(reward) && std::isnan(repeated))) {
      rewards.Add(call + ": a repeated call gave " + Fmt(repeated) + " after " + Fmt(reward));
    }
  }
}

void ModeProbabilitiesSumToOne(const Task& task) {
  Failures failures("ModeProbabilities are non-negative and sum to 1");
  for (const int n : kModeCounts) {
    for (const int prev : PreviousModes(n)) {
      const std::string call = ModeCall(n, prev);
      std::vector<double> p, again;
      if (!Try(failures, call, [&] { p = task.ModeProbabilities(n, prev); })) continue;
      CheckDistribution(failures, call, p, static_cast<std::size_t>(n), true);
      if (Try(failures, call + ", called again", [&] { again = task.ModeProbabilities(n, prev); }) && again != p) {
        failures.Add(call + ": a repeated call gave other probabilities");
      }
    }
  }
}

void ChildProbabilitiesSumToOne(const Task& task) {
  Failures failures("ChildProbabilities are non-negative and sum to 1");
  for (const int n : kChildCounts) {
    const std::string call = ChildCall(n);
    std::vector<double> p;
    if (Try(failures, call, [&] { p = task.ChildProbabilities(n); })) {
      CheckDistribution(failures, call, p, static_cast<std::size_t>(n), true);
    }
  }
}

void RelocationTimestepWeightsAreSound(const Task& task) {
  Failures failures("RelocationTimestepWeights are non-negative, not all zero, one per candidate timestep");
  for (const auto& [from, to] : kRelocationSpans) {
    const int current = from, last = to;  // copies: a lambda may not capture structured bindings before C++20
    const std::string call = RelocationCall(current, last);
    std::vector<double> w;
    if (Try(failures, call, [&] { w = task.RelocationTimestepWeights(current, last); })) {
      CheckDistribution(failures, call, w, static_cast<std::size_t>(last + 1 - current), false);
    }
  }
}

void ContactCandidateWeightsAreSound(const Task& task) {
  Failures failures("ContactCandidateWeight is finite, non-negative and the same on repeat");
  for (const auto& [call, candidate] : Candidates(SamplePaths())) {
    double weight = 0.0, again = 0.0;
    const ContactCandidate& c = candidate;  // a lambda may not capture structured bindings before C++20
    if (!Try(failures, call, [&] { weight = task.ContactCandidateWeight(c); })) continue;
    if (!std::isfinite(weight) || weight < 0.0) {
      failures.Add(call + " = " + Fmt(weight) + "; a weight must be finite and non-negative");
    }
    if (Try(failures, call + ", called again", [&] { again = task.ContactCandidateWeight(c); }) && again != weight &&
        !(std::isnan(again) && std::isnan(weight))) {
      failures.Add(call + ": a repeated call gave " + Fmt(again) + " after " + Fmt(weight));
    }
  }
}

void ValueEstimatesAreSound(const Task& task) {
  Failures failures("value estimates are finite and lambda is in [0, 1]");
  for (const bool flag : {false, true}) {
    const std::string arg = flag ? "(true)" : "(false)";
    double v = 0.0;
    if (Try(failures, "Level1ValueEstimate" + arg, [&] { v = task.Level1ValueEstimate(flag); }) && !std::isfinite(v)) {
      failures.Add("Level1ValueEstimate" + arg + " = " + Fmt(v) + "; it must be finite");
    }
    if (Try(failures, "ValueEstimateWeight" + arg, [&] { v = task.ValueEstimateWeight(flag); }) &&
        !InUnitInterval(v)) {
      failures.Add("ValueEstimateWeight" + arg + " = " + Fmt(v) + "; lambda must be in [0, 1]");
    }
  }
  double v = 0.0;
  if (Try(failures, "Level2ValueEstimate()", [&] { v = task.Level2ValueEstimate(); }) && !std::isfinite(v)) {
    failures.Add("Level2ValueEstimate() = " + Fmt(v) + "; it must be finite");
  }
}

}  // namespace

void RegisterTaskTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  if (plugin.kind != "task") return;
  const std::string suite = "Task/" + plugin.id;
  const std::string id = plugin.id;
  using Body = void (*)(const Task&);
  const std::pair<const char*, Body> tests[] = {
      {"Level1FeaturesAndRewards", [](const Task& task) { FeaturesAndRewards(task, 1); }},
      {"Level2FeaturesAndRewards", [](const Task& task) { FeaturesAndRewards(task, 2); }},
      {"ModeProbabilitiesSumToOne", &ModeProbabilitiesSumToOne},
      {"ChildProbabilitiesSumToOne", &ChildProbabilitiesSumToOne},
      {"RelocationTimestepWeightsAreSound", &RelocationTimestepWeightsAreSound},
      {"ContactCandidateWeightsAreSound", &ContactCandidateWeightsAreSound},
      {"ValueEstimatesAreSound", &ValueEstimatesAreSound},
  };
  for (const auto& [name, body] : tests) {
    Register(suite, name, [library, id, body = body] {
      const auto task = Configured<Task>(library, id);
      if (task) body(*task);
    });
  }
}

std::vector<Probe<Task>> TaskProbes() {
  std::vector<Probe<Task>> probes;
  const auto samples = std::make_shared<const std::vector<SamplePath>>(SamplePaths());
  for (std::size_t k = 0; k < samples->size(); ++k) {
    for (const int level : {1, 2}) {
      const std::string features = "Level" + std::to_string(level) + "Features";
      probes.push_back({features + " of " + (*samples)[k].Text() + " and the Level" + std::to_string(level) +
                            "Reward of them",
                        [samples, k, level](const Task& task) {
                          const PathSummary& path = (*samples)[k].path;
                          const Features f = level == 1 ? task.Level1Features(path) : task.Level2Features(path);
                          std::string s;
                          for (const Feature& feature : f) s += feature.name + " " + Exact(feature.value) + ", ";
                          return s + "reward " + Exact(level == 1 ? task.Level1Reward(f) : task.Level2Reward(f));
                        }});
    }
  }
  for (const int n : kModeCounts) {
    for (const int prev : PreviousModes(n)) {
      probes.push_back({ModeCall(n, prev), [n, prev](const Task& task) {
                          return Exact(task.ModeProbabilities(n, prev));
                        }});
    }
  }
  for (const int n : kChildCounts) {
    probes.push_back({ChildCall(n), [n](const Task& task) { return Exact(task.ChildProbabilities(n)); }});
  }
  for (const auto& [from, to] : kRelocationSpans) {
    const int current = from, last = to;
    probes.push_back({RelocationCall(current, last), [current, last](const Task& task) {
                        return Exact(task.RelocationTimestepWeights(current, last));
                      }});
  }
  for (const auto& [call, candidate] : Candidates(*samples)) {
    const ContactCandidate c = candidate;
    probes.push_back({call, [c](const Task& task) { return Exact(task.ContactCandidateWeight(c)); }});
  }
  probes.push_back({"the value estimates and lambda", [](const Task& task) {
                      std::string s;
                      for (const bool flag : {false, true}) {
                        s += Exact(task.Level1ValueEstimate(flag)) + " " + Exact(task.ValueEstimateWeight(flag)) + " ";
                      }
                      return s + Exact(task.Level2ValueEstimate());
                    }});
  return probes;
}

}  // namespace dexplan::conformance
