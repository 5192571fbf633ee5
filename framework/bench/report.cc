#include "dexplan/bench/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "dexplan/sdk/errors.h"
#include "dexplan/plan/plan_io.h"

namespace dexplan::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The pooled row "all". Pooled from per-group summaries, the median memory over all runs is unknown (the other
// medians are optionals and say so themselves).
struct Pool {
  GroupSummary summary;
  bool median_memory_known = true;
};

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
  return s;
}

Pool PoolRecords(const std::vector<RunRecord>& records) {
  std::vector<const RunRecord*> all;
  all.reserve(records.size());
  for (const auto& r : records) all.push_back(&r);
  return {SummarizeRuns("all", all), true};
}

// Counts, rates and maxima pool exactly; medians and percentiles only when one group holds every value they are
// taken over.
Pool PoolSummaries(const std::vector<GroupSummary>& groups) {
  Pool pool;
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

// Locale-independent number formatting (printf would follow a "," decimal locale).
std::string Fixed(double v, int decimals) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return "-";
  std::string s(buf, r.ptr);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);  // no "-0.0"
  return s;
}

std::string General(double v, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, digits);
  return r.ec == std::errc() ? std::string(buf, r.ptr) : "-";
}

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

std::string Markdown(const std::vector<GroupSummary>& ours, const Pool& ours_pool,
                     const std::vector<GroupSummary>* compare, const Pool* compare_pool, const std::string& title) {
  std::string md = "# " + Cell(title) + "\n\n";
  md += Row({"group", "runs", "success", "median s", "p90 s", "max s", "relocations (median)", "crashes", "timeouts",
             "peak MiB (max)"});
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& s : ours) md += SummaryRow(s);
  md += SummaryRow(ours_pool.summary);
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
          {"max_peak_memory_mib", Optional(s.max_peak_memory_mib)}};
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

json Json(const std::vector<GroupSummary>& ours, const Pool& ours_pool, const std::vector<GroupSummary>* compare,
          const Pool* compare_pool) {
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

// ---- SVG ----

std::string Xml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab and newlines are not allowed in XML 1.0 at all.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

// At most `chars` characters (UTF-8 code points, so that a cut never splits one), with "..." when cut.
std::string Shorten(const std::string& text, std::size_t chars) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // continuation byte
    if (count++ == chars) return text.substr(0, i) + "...";
  }
  return text;
}

std::string Px(double v) { return Fixed(v, 1); }

constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

struct Curve {
  std::string group;
  int runs = 0;
  int found = 0;
  std::vector<double> times;  // found runs' times to first plan, sorted
};

std::vector<Curve> Curves(const std::vector<RunRecord>& records) {
  std::vector<Curve> curves;
  std::unordered_map<std::string, std::size_t> index;
  for (const auto& r : records) {
    const auto [it, added] = index.emplace(r.group, curves.size());
    if (added) curves.push_back({r.group, 0, 0, {}});
    Curve& c = curves[it->second];
    ++c.runs;
    if (r.status != RunStatus::kFound) continue;
    ++c.found;
    if (r.time_to_first_plan_s && std::isfinite(*r.time_to_first_plan_s)) c.times.push_back(*r.time_to_first_plan_s);
  }
  for (auto& c : curves) std::sort(c.times.begin(), c.times.end());
  return curves;
}

// The time axis: a power of ten below the fastest first plan (not below 1 ms), up to the largest budget.
std::pair<double, double> TimeRange(const std::vector<RunRecord>& records, const std::vector<Curve>& curves) {
  double fastest = 0.0, top = 0.0;
  for (const auto& c : curves) {
    for (double t : c.times) {
      if (t > 0.0 && (fastest == 0.0 || t < fastest)) fastest = t;
      top = std::max(top, t);
    }
  }
  for (const auto& r : records) {
    if (std::isfinite(r.time_budget_s)) top = std::max(top, r.time_budget_s);
  }
  double low = 1e-3;
  if (fastest > 0.0) {
    low = std::pow(10.0, std::floor(std::log10(fastest)));
    if (low >= fastest) low /= 10.0;
  } else if (top > 0.0) {
    low = std::pow(10.0, std::floor(std::log10(top)) - 2.0);  // nothing found: two decades below the budget
  }
  low = std::max(low, 1e-3);
  const double high = top > low * 1.001 ? top : low * 10.0;
  return {low, high};
}

// Tick positions with labels: the powers of ten in range, or 1-2-5 steps when the range spans less than a decade.
std::vector<double> TimeTicks(double low, double high, bool& decades) {
  const auto first = static_cast<int>(std::ceil(std::log10(low) - 1e-9));
  const auto last = static_cast<int>(std::floor(std::log10(high) + 1e-9));
  std::vector<double> ticks;
  decades = last - first >= 1;
  for (int k = first - 1; k <= last; ++k) {
    for (double m : decades ? std::vector<double>{1.0} : std::vector<double>{1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, k);
      if (t >= low * (1 - 1e-9) && t <= high * (1 + 1e-9)) ticks.push_back(t);
    }
  }
  if (ticks.size() < 2) ticks = {low, high};
  return ticks;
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

std::string ReportMarkdown(const std::vector<GroupSummary>& ours, const std::vector<GroupSummary>* compare,
                           const std::string& title) {
  const Pool ours_pool = PoolSummaries(ours);
  const Pool compare_pool = compare ? PoolSummaries(*compare) : Pool();
  return Markdown(ours, ours_pool, compare, &compare_pool, title);
}

json ReportJson(const std::vector<GroupSummary>& ours, const std::vector<GroupSummary>* compare) {
  const Pool ours_pool = PoolSummaries(ours);
  const Pool compare_pool = compare ? PoolSummaries(*compare) : Pool();
  return Json(ours, ours_pool, compare, &compare_pool);
}

std::string ReportMarkdown(const std::vector<RunRecord>& ours, const std::vector<RunRecord>* compare,
                           const std::string& title) {
  const std::vector<GroupSummary> theirs = compare ? Summarize(*compare) : std::vector<GroupSummary>();
  const Pool compare_pool = compare ? PoolRecords(*compare) : Pool();
  return Markdown(Summarize(ours), PoolRecords(ours), compare ? &theirs : nullptr, &compare_pool, title);
}

json ReportJson(const std::vector<RunRecord>& ours, const std::vector<RunRecord>* compare) {
  const std::vector<GroupSummary> theirs = compare ? Summarize(*compare) : std::vector<GroupSummary>();
  const Pool compare_pool = compare ? PoolRecords(*compare) : Pool();
  return Json(Summarize(ours), PoolRecords(ours), compare ? &theirs : nullptr, &compare_pool);
}

std::string SuccessCurveSvg(const std::vector<RunRecord>& records, const std::string& title) {
  const std::vector<Curve> curves = Curves(records);
  const auto [low, high] = TimeRange(records, curves);
  constexpr double kWidth = 720, kLeft = 64, kTop = 48, kPlotWidth = 456, kPlotHeight = 336, kLegendStep = 20;
  // A long legend makes the picture taller rather than running off its bottom.
  const double height = std::max(440.0, kTop + 16 + kLegendStep * static_cast<double>(curves.size()) + 16);
  const double log_low = std::log10(low), log_span = std::log10(high) - log_low;
  auto x = [&](double t) { return kLeft + kPlotWidth * (std::log10(std::max(t, low)) - log_low) / log_span; };
  auto y = [&](double fraction) { return kTop + kPlotHeight * (1.0 - fraction); };
  const double bottom = kTop + kPlotHeight, right = kLeft + kPlotWidth;

  const std::string size = "width=\"" + Fixed(kWidth, 0) + "\" height=\"" + Fixed(height, 0) + "\"";
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" " + size + " viewBox=\"0 0 " + Fixed(kWidth, 0) + " " +
                    Fixed(height, 0) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<title>" + Xml(title) + "</title>\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + Px(kLeft + kPlotWidth / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" +
         Xml(title) + "</text>\n";

  // Grid and ticks.
  svg += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (int pct = 0; pct <= 100; pct += 20) {
    const double py = y(pct / 100.0);
    svg += "<line x1=\"" + Px(kLeft) + "\" y1=\"" + Px(py) + "\" x2=\"" + Px(right) + "\" y2=\"" + Px(py) + "\"/>\n";
  }
  bool decades = false;
  const std::vector<double> ticks = TimeTicks(low, high, decades);
  if (decades) {
    // Unlabelled lines at 2..9 times each power of ten show the scale is logarithmic.
    for (int k = static_cast<int>(std::floor(log_low)); k <= static_cast<int>(std::ceil(std::log10(high))); ++k) {
      for (int m = 2; m <= 9; ++m) {
        const double t = m * std::pow(10.0, k);
        if (t <= low || t >= high) continue;
        svg += "<line x1=\"" + Px(x(t)) + "\" y1=\"" + Px(kTop) + "\" x2=\"" + Px(x(t)) + "\" y2=\"" + Px(bottom) +
               "\" stroke=\"#f0f0f0\"/>\n";
      }
    }
  }
  for (double t : ticks) {
    svg += "<line x1=\"" + Px(x(t)) + "\" y1=\"" + Px(kTop) + "\" x2=\"" + Px(x(t)) + "\" y2=\"" + Px(bottom) +
           "\"/>\n";
  }
  svg += "</g>\n";
  svg += "<g text-anchor=\"middle\">\n";
  for (double t : ticks) {
    svg += "<text x=\"" + Px(x(t)) + "\" y=\"" + Px(bottom + 18) + "\">" + General(t, 3) + "</text>\n";
  }
  svg += "</g>\n<g text-anchor=\"end\">\n";
  for (int pct = 0; pct <= 100; pct += 20) {
    svg += "<text x=\"" + Px(kLeft - 6) + "\" y=\"" + Px(y(pct / 100.0) + 4) + "\">" + std::to_string(pct) +
           " %</text>\n";
  }
  svg += "</g>\n";
  svg += "<rect x=\"" + Px(kLeft) + "\" y=\"" + Px(kTop) + "\" width=\"" + Px(kPlotWidth) + "\" height=\"" +
         Px(kPlotHeight) + "\" fill=\"none\" stroke=\"black\"/>\n";
  svg += "<text x=\"" + Px(kLeft + kPlotWidth / 2) + "\" y=\"" + Px(bottom + 40) +
         "\" text-anchor=\"middle\">time to first plan (s, log scale)</text>\n";
  svg += "<text transform=\"translate(18 " + Px(kTop + kPlotHeight / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">runs solved (%)</text>\n";
  if (curves.empty()) {
    svg += "<text x=\"" + Px(kLeft + kPlotWidth / 2) + "\" y=\"" + Px(kTop + kPlotHeight / 2) +
           "\" text-anchor=\"middle\" fill=\"#888888\">no runs</text>\n";
  }

  // One step curve and legend entry per group; after the palette's colours run out, dashed lines tell them apart.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    const std::string colour = kPalette[i % kPaletteSize];
    const std::string dash = i >= kPaletteSize ? " stroke-dasharray=\"6 3\"" : "";
    const double runs = static_cast<double>(c.runs);
    std::size_t solved = 0;
    while (solved < c.times.size() && c.times[solved] <= low) ++solved;
    std::string points = Px(x(low)) + "," + Px(y(static_cast<double>(solved) / runs));
    while (solved < c.times.size()) {
      const double t = c.times[solved];
      const std::string before = Px(y(static_cast<double>(solved) / runs));
      while (solved < c.times.size() && c.times[solved] == t) ++solved;
      points += " " + Px(x(t)) + "," + before + " " + Px(x(t)) + "," + Px(y(static_cast<double>(solved) / runs));
    }
    points += " " + Px(x(high)) + "," + Px(y(static_cast<double>(solved) / runs));
    const std::string rate = Fixed(100.0 * c.found / runs, 1) + " %";
    svg += "<g>\n<title>" + Xml(c.group + ": " + rate + " of " + std::to_string(c.runs) + " runs") + "</title>\n";
    svg += "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\" stroke-linejoin=\"round\"" + dash +
           " points=\"" + points + "\"/>\n";
    const double ly = kTop + 16 + kLegendStep * static_cast<double>(i);
    svg += "<line x1=\"" + Px(right + 16) + "\" y1=\"" + Px(ly) + "\" x2=\"" + Px(right + 40) + "\" y2=\"" + Px(ly) +
           "\" stroke=\"" + colour + "\" stroke-width=\"2\"" + dash + "/>\n";
    svg += "<text x=\"" + Px(right + 46) + "\" y=\"" + Px(ly + 4) + "\">" + Xml(Shorten(c.group, 22)) + " (" + rate +
           ")</text>\n</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

namespace {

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

void WriteReport(const std::vector<RunRecord>& records, const std::vector<RunRecord>* compare,
                 const std::string& folder, const std::string& title) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError("cannot create the report folder " + folder + ": " + ec.message());
  const fs::path dir(folder);
  WriteFileAtomically((dir / "report.md").string(), ReportMarkdown(records, compare, title) + RunLinks(records, folder));
  // Names that are not UTF-8 (from hand-made records) are replaced rather than failing the whole report.
  WriteFileAtomically((dir / "report.json").string(),
                      ReportJson(records, compare).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  WriteFileAtomically((dir / "success.svg").string(), SuccessCurveSvg(records, title));
}

}  // namespace dexplan::bench
