#pragma once
/// @file
/// Benchmark reports: per-group statistics of run records, as a Markdown table, as JSON, and as an SVG plot of the
/// success rate against the time budget; optionally side by side with another set of records.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "dexplan/bench/results.h"

namespace dexplan::bench {

/// What Level 3 did over a group's found runs with an optimizer. Ratios are after / before per plan whose result was
/// kept, then the median; the margin counts compare the smallest friction-cone margins of those plans.
struct Level3Summary {
  int runs = 0;  ///< found runs in which an optimizer ran
  int kept = 0;  ///< ... whose result verified and is the plan
  std::optional<double> median_seconds;      ///< the optimizer's own time
  std::optional<double> median_time_share;   ///< its time over the search's
  std::optional<double> median_execution_before_s;
  std::optional<double> median_execution_after_s;
  std::optional<double> median_execution_ratio;
  std::optional<double> median_linear_acceleration_ratio;
  std::optional<double> median_angular_acceleration_ratio;
  std::optional<double> median_joint_acceleration_ratio;
  int margins_compared = 0;
  int margins_larger = 0;
};

struct GroupSummary {
  std::string group;
  int runs = 0;
  int found = 0;
  int no_plan = 0;
  int crashes = 0;
  int timeouts = 0;
  int errors = 0;  ///< invalid input or plugin errors
  double success_rate = 0.0;  ///< found / runs
  /// Over the found runs (nullopt when none was found).
  std::optional<double> median_time_to_first_plan_s;
  std::optional<double> p90_time_to_first_plan_s;
  std::optional<double> max_time_to_first_plan_s;
  std::optional<double> median_relocations;
  std::optional<double> median_steps;
  /// Over all runs.
  double median_peak_memory_mib = 0.0;
  double max_peak_memory_mib = 0.0;
  /// When any run had an optimizer.
  std::optional<Level3Summary> level3;
};

/// One summary per group, in the order groups first appear in `records`.
std::vector<GroupSummary> Summarize(const std::vector<RunRecord>& records);

/// The median and percentiles by linear interpolation between order statistics (p in [0, 1]).
/// @throws std::invalid_argument when `values` is empty or holds NaN, or when p is outside [0, 1].
double Percentile(std::vector<double> values, double p);

/// A Markdown report: a table with a row per group (runs, success rate, median / 90th percentile / max time to
/// first plan, median relocations, crashes and timeouts, peak memory), a Level-3 table where a run had an optimizer
/// (Level3Summary), and with `compare`, the other set's success
/// rate and median beside each group it also has, the ratio of medians (ours / theirs) and the change in success
/// rate. The last row, "all", pools every group: its counts, success rate and maxima are exact, but medians and
/// percentiles cannot be pooled from per-group summaries, so they show "-" unless a single group has found runs
/// (use the overload taking the records for exact ones).
std::string ReportMarkdown(const std::vector<GroupSummary>& ours, const std::vector<GroupSummary>* compare = nullptr,
                           const std::string& title = "dexplan bench");
/// {"groups": [...], "all": {...}, "compare": [...], "compare_all": {...}}: the GroupSummary fields by name, null
/// for absent values; the compare entries hold success_rate_ours/_theirs, success_change (ours - theirs, as a
/// fraction like success_rate), median_ours/_theirs (time to first plan) and median_ratio (ours / theirs). "all" is
/// pooled as in ReportMarkdown.
nlohmann::json ReportJson(const std::vector<GroupSummary>& ours, const std::vector<GroupSummary>* compare = nullptr);

/// As above, from the records, so that the pooled row "all" has exact medians and percentiles over all found runs.
std::string ReportMarkdown(const std::vector<RunRecord>& ours, const std::vector<RunRecord>* compare = nullptr,
                           const std::string& title = "dexplan bench");
nlohmann::json ReportJson(const std::vector<RunRecord>& ours, const std::vector<RunRecord>* compare = nullptr);

/// An SVG plot: for each group, the fraction of its runs that had found a plan by time t (time to first plan <= t),
/// against t from the smallest first-plan time to the largest time budget, on a logarithmic time axis, with a
/// legend; a self-contained file. Only found runs with a time to first plan count as solved (so a group's curve
/// can end below its success rate when records lack times); the text ends with "</svg>" and a newline.
std::string SuccessCurveSvg(const std::vector<RunRecord>& records, const std::string& title = "success rate against time budget");

/// Writes report.md, report.json and success.svg into `folder` (created if needed), each whole or not at all.
void WriteReport(const std::vector<RunRecord>& records, const std::vector<RunRecord>* compare,
                 const std::string& folder, const std::string& title = "dexplan bench");

}  // namespace dexplan::bench
