#include "dexplan/bench/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

#include <nlohmann/json.hpp>

#include "dexplan/plan/plan_io.h"
#include "dexplan/sdk/errors.h"
#include "number_format.h"
#include "stats.h"

namespace dexplan::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string Seconds(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return "-";
  // Two decimals would show a fast planner's 0.004 s as 0.00.
  if (*v != 0.0 && std::abs(*v) < 0.1) return General(*v, 3);
  return Fixed(*v, 2);
}

std::string Median(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return "-";
  return std::trunc(*v) == *v ? Fixed(*v, 0) : Fixed(*v, 1);
}

std::string Percent(int found, int runs) {
  if (runs <= 0) return "-";
  return Fixed(100.0 * found / runs, 1) + " % (" + std::to_string(found) + "/" + std::to_string(runs) + ")";
}

std::string PointsChange(double ours, double theirs) {
  const std::string text = Fixed(100.0 * (ours - theirs), 1);
  if (text == "0.0") return "0.0 pp";
  return (text.front() == '-' ? text : "+" + text) + " pp";
}

// A group's median time to first plan, NaN when it has none (or no group). Plain doubles here rather than optionals:
// GCC 12 warns (wrongly) that an optional copied through a conditional may be used uninitialized.
double MedianOrNan(const GroupSummary* s) {
  return s != nullptr ? s->median_time_to_first_plan_s.value_or(std::numeric_limits<double>::quiet_NaN())
                      : std::numeric_limits<double>::quiet_NaN();
}

std::optional<double> Known(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

std::optional<double> Ratio(double ours, double theirs) {
  if (!std::isfinite(ours) || !std::isfinite(theirs) || theirs <= 0.0) return std::nullopt;
  return ours / theirs;
}

// A table cell: a "|" would end the cell, a newline the table.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string Row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const auto& c : cells) row += " " + c + " |";
  return row + "\n";
}

std::string SummaryRow(const GroupSummary& s) {
  return Row({Cell(s.group), std::to_string(s.runs), Percent(s.found, s.runs), Seconds(s.median_time_to_first_plan_s),
              Seconds(s.p90_time_to_first_plan_s), Seconds(s.max_time_to_first_plan_s), Median(s.median_relocations),
              std::to_string(s.crashes), std::to_string(s.timeouts),
              s.runs > 0 ? Fixed(s.max_peak_memory_mib, 1) : std::string("-")});
}

// Each group of either set with its counterpart in the other (nullptr when it has none): ours in order, then the
// groups only theirs has.
std::vector<std::pair<const GroupSummary*, const GroupSummary*>> Match(const std::vector<GroupSummary>& ours,
                                                                      const std::vector<GroupSummary>& theirs) {
  auto find = [](const std::vector<GroupSummary>& in, const std::string& group) -> const GroupSummary* {
    for (const auto& s : in) {
      if (s.group == group) return &s;
    }
    return nullptr;
  };
  std::vector<std::pair<const GroupSummary*, const GroupSummary*>> pairs;
  for (const auto& s : ours) pairs.emplace_back(&s, find(theirs, s.group));
  for (const auto& s : theirs) {
    if (!find(ours, s.group)) pairs.emplace_back(nullptr, &s);
  }
  return pairs;
}

std::string CompareRow(const GroupSummary* ours, const GroupSummary* theirs) {
  const double median_ours = MedianOrNan(ours);
  const double median_theirs = MedianOrNan(theirs);
  const std::optional<double> ratio = Ratio(median_ours, median_theirs);
  const bool both_ran = ours && theirs && ours->runs > 0 && theirs->runs > 0;
  return Row({Cell(ours ? ours->group : theirs->group), ours ? Percent(ours->found, ours->runs) : "-",
              theirs ? Percent(theirs->found, theirs->runs) : "-",
              both_ran ? PointsChange(ours->success_rate, theirs->success_rate) : "-", Seconds(median_ours),
              Seconds(median_theirs), ratio ? Fixed(*ratio, 2) : "-"});
}

std::string Markdown(const std::vector<GroupSummary>& ours, const PooledSummary& ours_pool,
                     const std::vector<GroupSummary>* compare, const PooledSummary* compare_pool,
                     const std::string& title) {
  std::string md = "# " + Cell(title) + "\n\n";
  md += Row({"group", "runs", "success", "median s", "p90 s", "max s", "relocations (median)", "crashes", "timeouts",
             "peak MiB (max)"});
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& s : ours) md += SummaryRow(s);
  md += SummaryRow(ours_pool.summary);
  if (std::any_of(ours.begin(), ours.end(), [](const GroupSummary& g) { return g.level3.has_value(); })) {
    md += "\n## Level 3\n\n";
    md += "Found runs with an optimizer; kept: its result verified and is the plan. Execution in seconds at the "
          "limits, before (the search's plan at one fixed speed within the same limits) and after; ratios are after / "
          "before per kept plan, medians (accelerations time-normalised: as if each plan lasted 1 s); margin: the plans whose smallest friction-cone margin grew.\n\n";
    md += Row({"group", "plans", "kept", "optimizer s", "of search time", "execution s before", "after", "ratio",
               "linear accel ratio", "angular accel ratio", "joint accel ratio", "margin larger"});
    md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    auto level3_row = [](const GroupSummary& g) {
      if (!g.level3) return std::string();
      const Level3Summary& l = *g.level3;
      auto ratio = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? General(*v, 3) : std::string("-"); };
      auto share = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? Fixed(100.0 * *v, 1) + " %" : std::string("-"); };
      return Row({Cell(g.group), std::to_string(l.runs), Percent(l.kept, l.runs), Seconds(l.median_seconds),
                  share(l.median_time_share), Seconds(l.median_execution_before_s), Seconds(l.median_execution_after_s),
                  ratio(l.median_execution_ratio), ratio(l.median_linear_acceleration_ratio),
                  ratio(l.median_angular_acceleration_ratio), ratio(l.median_joint_acceleration_ratio),
                  Percent(l.margins_larger, l.margins_compared)});
    };
    for (const auto& g : ours) md += level3_row(g);
    md += level3_row(ours_pool.summary);
  }
  if (compare) {
    md += "\n## Compared with the other results\n\n";
    md += "Times are seconds to the first plan; the change is in percentage points, the ratio is ours / theirs.\n\n";
    md += Row({"group", "success (ours)", "success (theirs)", "change", "median s (ours)", "median s (theirs)",
               "ratio of medians"});
    md += "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [o, t] : Match(ours, *compare)) md += CompareRow(o, t);
    md += CompareRow(&ours_pool.summary, &compare_pool->summary);
  }
  return md;
}

json Optional(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

json SummaryJson(const GroupSummary& s, bool median_memory_known) {
  return {{"group", s.group},
          {"runs", s.runs},
          {"found", s.found},
          {"no_plan", s.no_plan},
          {"crashes", s.crashes},
          {"timeouts", s.timeouts},
          {"errors", s.errors},
          {"success_rate", s.success_rate},
          {"median_time_to_first_plan_s", Optional(s.median_time_to_first_plan_s)},
          {"p90_time_to_first_plan_s", Optional(s.p90_time_to_first_plan_s)},
          {"max_time_to_first_plan_s", Optional(s.max_time_to_first_plan_s)},
          {"median_relocations", Optional(s.median_relocations)},
          {"median_steps", Optional(s.median_steps)},
          {"median_peak_memory_mib",
           median_memory_known ? Optional(s.median_peak_memory_mib) : json(nullptr)},
          {"max_peak_memory_mib", Optional(s.max_peak_memory_mib)},
          {"level3", s.level3 ? json{{"runs", s.level3->runs},
                                     {"kept", s.level3->kept},
                                     {"median_seconds", Optional(s.level3->median_seconds)},
                                     {"median_time_share", Optional(s.level3->median_time_share)},
                                     {"median_execution_before_s", Optional(s.level3->median_execution_before_s)},
                                     {"median_execution_after_s", Optional(s.level3->median_execution_after_s)},
                                     {"median_execution_ratio", Optional(s.level3->median_execution_ratio)},
                                     {"median_linear_acceleration_ratio", Optional(s.level3->median_linear_acceleration_ratio)},
                                     {"median_angular_acceleration_ratio", Optional(s.level3->median_angular_acceleration_ratio)},
                                     {"median_joint_acceleration_ratio", Optional(s.level3->median_joint_acceleration_ratio)},
                                     {"margins_compared", s.level3->margins_compared},
                                     {"margins_larger", s.level3->margins_larger}}
                              : json(nullptr)}};
}

json CompareJson(const GroupSummary* ours, const GroupSummary* theirs) {
  const double median_ours = MedianOrNan(ours);
  const double median_theirs = MedianOrNan(theirs);
  const bool both_ran = ours && theirs && ours->runs > 0 && theirs->runs > 0;
  return {{"group", ours ? ours->group : theirs->group},
          {"success_rate_ours", ours ? json(ours->success_rate) : json(nullptr)},
          {"success_rate_theirs", theirs ? json(theirs->success_rate) : json(nullptr)},
          {"success_change", both_ran ? json(ours->success_rate - theirs->success_rate) : json(nullptr)},
          {"median_ours", Optional(Known(median_ours))},
          {"median_theirs", Optional(Known(median_theirs))},
          {"median_ratio", Optional(Ratio(median_ours, median_theirs))}};
}

json Json(const std::vector<GroupSummary>& ours, const PooledSummary& ours_pool,
          const std::vector<GroupSummary>* compare, const PooledSummary* compare_pool) {
  json groups = json::array();
  for (const auto& s : ours) groups.push_back(SummaryJson(s, true));
  json j = {{"groups", groups}, {"all", SummaryJson(ours_pool.summary, ours_pool.median_memory_known)}};
  if (compare) {
    json entries = json::array();
    for (const auto& [o, t] : Match(ours, *compare)) entries.push_back(CompareJson(o, t));
    j["compare"] = entries;
    j["compare_all"] = CompareJson(&ours_pool.summary, &compare_pool->summary);
  }
  return j;
}

// Links to each run's plan page (plan.html in its folder), relative to the report, a line per group; runs without
// a page (no plan, a crash) are listed by seed and status.
std::string RunLinks(const std::vector<RunRecord>& records, const std::string& folder) {
  std::vector<std::string> groups;
  for (const auto& r : records) {
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);
  }
  std::string text = "\n## Runs\n\nEach run's plan, in the viewer (`plan.html` in the run's folder):\n\n";
  const fs::path base = fs::absolute(folder).lexically_normal();
  for (const auto& group : groups) {
    text += "- " + Cell(group) + ":";
    for (const auto& r : records) {
      if (r.group != group) continue;
      const std::string seed = std::to_string(r.seed);
      const fs::path page = fs::path(r.out) / "plan.html";
      std::error_code ec;
      if (!r.out.empty() && r.status == RunStatus::kFound && fs::is_regular_file(page, ec)) {
        fs::path link = page.lexically_normal().lexically_relative(base);
        if (link.empty()) link = page;
        text += " [" + seed + "](" + link.generic_string() + ")";
      } else if (r.status == RunStatus::kFound) {
        text += " " + seed + " (found; no plan.html)";
      } else {
        text += " " + seed + " (" + RunStatusName(r.status) + ")";
      }
    }
    text += "\n";
  }
  return text;
}

}  // namespace

std::string ReportMarkdown(const std::vector<GroupSummary>& ours, const std::vector<GroupSummary>* compare,
                           const std::string& title) {
  const PooledSummary ours_pool = PoolSummaries(ours);
  const PooledSummary compare_pool = compare ? PoolSummaries(*compare) : PooledSummary();
  return Markdown(ours, ours_pool, compare, &compare_pool, title);
}

json ReportJson(const std::vector<GroupSummary>& ours, const std::vector<GroupSummary>* compare) {
  const PooledSummary ours_pool = PoolSummaries(ours);
  const PooledSummary compare_pool = compare ? PoolSummaries(*compare) : PooledSummary();
  return Json(ours, ours_pool, compare, &compare_pool);
}

std::string ReportMarkdown(const std::vector<RunRecord>& ours, const std::vector<RunRecord>* compare,
                           const std::string& title) {
  const std::vector<GroupSummary> theirs = compare ? Summarize(*compare) : std::vector<GroupSummary>();
  const PooledSummary compare_pool = compare ? PoolRecords(*compare) : PooledSummary();
  return Markdown(Summarize(ours), PoolRecords(ours), compare ? &theirs : nullptr, &compare_pool, title);
}

json ReportJson(const std::vector<RunRecord>& ours, const std::vector<RunRecord>* compare) {
  const std::vector<GroupSummary> theirs = compare ? Summarize(*compare) : std::vector<GroupSummary>();
  const PooledSummary compare_pool = compare ? PoolRecords(*compare) : PooledSummary();
  return Json(Summarize(ours), PoolRecords(ours), compare ? &theirs : nullptr, &compare_pool);
}

void WriteReport(const std::vector<RunRecord>& records, const std::vector<RunRecord>* compare,
                 const std::string& folder, const std::string& title) {
  CreateOutputFolder(folder, "give --out a folder you can write into for the report");
  const fs::path dir(folder);
  WriteFileAtomically((dir / "report.md").string(), ReportMarkdown(records, compare, title) + RunLinks(records, folder));
  // Names that are not UTF-8 (from hand-made records) are replaced rather than failing the whole report.
  WriteFileAtomically((dir / "report.json").string(),
                      ReportJson(records, compare).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  WriteFileAtomically((dir / "success.svg").string(), SuccessCurveSvg(records, title));
}

}  // namespace dexplan::bench
