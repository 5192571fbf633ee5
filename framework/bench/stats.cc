#include "stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace dexplan::bench {

namespace {

std::optional<double> MedianOf(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return Percentile(v, 0.5);
}

std::optional<Level3Summary> SummarizeLevel3(const std::vector<const RunRecord*>& runs) {
  Level3Summary s;
  std::vector<double> seconds, share, before, after, execution, linear, angular, joint;
  auto ratio = [](double a, double b, std::vector<double>& into) {
    // A plan that does not rotate (or translate) has nothing to compare there.
    if (b > 1e-9 && std::isfinite(a) && std::isfinite(b)) into.push_back(a / b);
  };
  bool any = false;
  for (const RunRecord* r : runs) {
    if (!r->level3) continue;
    any = true;
    if (r->status != RunStatus::kFound) continue;
    const Level3Record& l = *r->level3;
    ++s.runs;
    seconds.push_back(l.seconds);
    if (r->total_time_s > 0.0) share.push_back(l.seconds / r->total_time_s);
    before.push_back(l.before.execution_s);
    if (!l.kept || !l.after) continue;
    ++s.kept;
    const TrajectoryRecord& a = *l.after;
    after.push_back(a.execution_s);
    ratio(a.execution_s, l.before.execution_s, execution);
    ratio(a.linear_acceleration, l.before.linear_acceleration, linear);
    ratio(a.angular_acceleration, l.before.angular_acceleration, angular);
    if (a.joint_acceleration && l.before.joint_acceleration) ratio(*a.joint_acceleration, *l.before.joint_acceleration, joint);
    if (a.min_cone_margin_rad && l.before.min_cone_margin_rad) {
      ++s.margins_compared;
      s.margins_larger += *a.min_cone_margin_rad > *l.before.min_cone_margin_rad;
    }
  }
  if (!any) return std::nullopt;
  s.median_seconds = MedianOf(seconds);
  s.median_time_share = MedianOf(share);
  s.median_execution_before_s = MedianOf(before);
  s.median_execution_after_s = MedianOf(after);
  s.median_execution_ratio = MedianOf(execution);
  s.median_linear_acceleration_ratio = MedianOf(linear);
  s.median_angular_acceleration_ratio = MedianOf(angular);
  s.median_joint_acceleration_ratio = MedianOf(joint);
  return s;
}

// One group's (or the pool's) statistics from its runs.
GroupSummary SummarizeRuns(const std::string& group, const std::vector<const RunRecord*>& runs) {
  GroupSummary s;
  s.group = group;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> times, relocations, steps, memory;
  for (const RunRecord* r : runs) {
    switch (r->status) {
      case RunStatus::kFound: ++s.found; break;
      case RunStatus::kNoPlan: ++s.no_plan; break;
      case RunStatus::kInvalidInput:
      case RunStatus::kPluginError: ++s.errors; break;
      case RunStatus::kCrash: ++s.crashes; break;
      case RunStatus::kTimeout: ++s.timeouts; break;
    }
    if (r->status == RunStatus::kFound) {
      // Other planners' records may lack the time; such runs still count as found.
      if (r->time_to_first_plan_s && std::isfinite(*r->time_to_first_plan_s)) times.push_back(*r->time_to_first_plan_s);
      relocations.push_back(r->relocations);
      steps.push_back(r->steps);
    }
    if (std::isfinite(r->peak_memory_mib)) memory.push_back(r->peak_memory_mib);
  }
  if (s.runs > 0) s.success_rate = static_cast<double>(s.found) / static_cast<double>(s.runs);
  if (!times.empty()) {
    s.median_time_to_first_plan_s = Percentile(times, 0.5);
    s.p90_time_to_first_plan_s = Percentile(times, 0.9);
    s.max_time_to_first_plan_s = *std::max_element(times.begin(), times.end());
  }
  if (!relocations.empty()) s.median_relocations = Percentile(relocations, 0.5);
  if (!steps.empty()) s.median_steps = Percentile(steps, 0.5);
  if (!memory.empty()) {
    s.median_peak_memory_mib = Percentile(memory, 0.5);
    s.max_peak_memory_mib = *std::max_element(memory.begin(), memory.end());
  }
  s.level3 = SummarizeLevel3(runs);
  return s;
}

}  // namespace

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("Percentile of no values");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("Percentile: p must be in [0, 1]");
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); })) {
    throw std::invalid_argument("Percentile: the values hold NaN");
  }
  std::sort(values.begin(), values.end());
  const double position = p * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  if (fraction == 0.0) return values[lower];  // also keeps infinities out of inf - inf
  return values[lower] + fraction * (values[upper] - values[lower]);
}

std::vector<GroupSummary> Summarize(const std::vector<RunRecord>& records) {
  std::vector<std::string> order;
  std::vector<std::vector<const RunRecord*>> runs;
  std::unordered_map<std::string, std::size_t> index;
  for (const auto& r : records) {
    const auto [it, added] = index.emplace(r.group, order.size());
    if (added) {
      order.push_back(r.group);
      runs.emplace_back();
    }
    runs[it->second].push_back(&r);
  }
  std::vector<GroupSummary> summaries;
  summaries.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) summaries.push_back(SummarizeRuns(order[i], runs[i]));
  return summaries;
}

PooledSummary PoolRecords(const std::vector<RunRecord>& records) {
  std::vector<const RunRecord*> all;
  all.reserve(records.size());
  for (const auto& r : records) all.push_back(&r);
  return {SummarizeRuns("all", all), true};
}

PooledSummary PoolSummaries(const std::vector<GroupSummary>& groups) {
  PooledSummary pool;
  GroupSummary& p = pool.summary;
  if (groups.size() == 1) {
    p = groups.front();
    p.group = "all";
    return pool;
  }
  p.group = "all";
  pool.median_memory_known = false;
  const GroupSummary* only_found = nullptr;
  int groups_with_found = 0;
  for (const auto& g : groups) {
    p.runs += g.runs;
    p.found += g.found;
    p.no_plan += g.no_plan;
    p.crashes += g.crashes;
    p.timeouts += g.timeouts;
    p.errors += g.errors;
    p.max_peak_memory_mib = std::max(p.max_peak_memory_mib, g.max_peak_memory_mib);
    if (g.max_time_to_first_plan_s) {
      p.max_time_to_first_plan_s = std::max(p.max_time_to_first_plan_s.value_or(*g.max_time_to_first_plan_s),
                                            *g.max_time_to_first_plan_s);
    }
    if (g.found > 0) {
      ++groups_with_found;
      only_found = &g;
    }
    if (g.level3) {
      // Counts pool; medians do not.
      if (!p.level3) p.level3 = Level3Summary{};
      p.level3->runs += g.level3->runs;
      p.level3->kept += g.level3->kept;
      p.level3->margins_compared += g.level3->margins_compared;
      p.level3->margins_larger += g.level3->margins_larger;
    }
  }
  if (p.runs > 0) p.success_rate = static_cast<double>(p.found) / static_cast<double>(p.runs);
  if (groups_with_found == 1) {
    p.median_time_to_first_plan_s = only_found->median_time_to_first_plan_s;
    p.p90_time_to_first_plan_s = only_found->p90_time_to_first_plan_s;
    p.median_relocations = only_found->median_relocations;
    p.median_steps = only_found->median_steps;
  }
  return pool;
}

}  // namespace dexplan::bench
