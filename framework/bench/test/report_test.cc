#include "dexplan/bench/report.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dexplan/sdk/errors.h"

namespace dexplan::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

RunRecord MakeRun(const std::string& group, RunStatus status, std::optional<double> time = std::nullopt,
              int relocations = 0, int steps = 0, double memory = 0.0) {
  static int next = 0;
  RunRecord r;
  r.group = group;
  r.seed = static_cast<std::uint64_t>(++next);
  r.id = group + "/" + std::to_string(r.seed);
  r.task = "/tasks/" + group + ".yaml";
  r.status = status;
  r.time_to_first_plan_s = time;
  r.relocations = relocations;
  r.steps = steps;
  r.peak_memory_mib = memory;
  r.time_budget_s = 10.0;
  return r;
}

// box: 3 of 4 found (1, 2, 4 s); peg: a crash and a timeout; cup: 1 of 3 found, two errors. Interleaved, so that
// groups keep the order they first appear in.
std::vector<RunRecord> Ours() {
  return {MakeRun("box", RunStatus::kFound, 1.0, 1, 10, 100.0),   MakeRun("peg", RunStatus::kCrash, {}, 0, 0, 50.0),
          MakeRun("box", RunStatus::kFound, 4.0, 6, 30, 300.0),   MakeRun("cup", RunStatus::kFound, 0.5, 0, 5, 10.0),
          MakeRun("box", RunStatus::kNoPlan, {}, 0, 0, 400.0),    MakeRun("peg", RunStatus::kTimeout, {}, 0, 0, 60.0),
          MakeRun("cup", RunStatus::kInvalidInput, {}, 0, 0, 0.0), MakeRun("box", RunStatus::kFound, 2.0, 2, 20, 200.0),
          MakeRun("cup", RunStatus::kPluginError, {}, 0, 0, 0.0)};
}

// box: 1 of 2 found (4 s); rod (only here): 1 of 1 (1 s).
std::vector<RunRecord> Theirs() {
  return {MakeRun("box", RunStatus::kFound, 4.0, 3, 10, 80.0), MakeRun("box", RunStatus::kNoPlan, {}, 0, 0, 90.0),
          MakeRun("rod", RunStatus::kFound, 1.0, 1, 4, 70.0)};
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Percentile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(Percentile({10, 9, 8, 7, 6, 5, 4, 3, 2, 1}, 0.9), 9.1);
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 4}, 0.9), 3.6);
  EXPECT_DOUBLE_EQ(Percentile({7}, 0.9), 7.0);
  EXPECT_DOUBLE_EQ(Percentile({0, 100}, 0.25), 25.0);
}

TEST(Percentile, RejectsWhatHasNoPercentile) {
  EXPECT_THROW(Percentile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(Percentile({1, 2}, 1.5), std::invalid_argument);
  EXPECT_THROW(Percentile({1, 2}, -0.1), std::invalid_argument);
  EXPECT_THROW(Percentile({1, std::nan("")}, 0.5), std::invalid_argument);
}

TEST(Summarize, CountsAndStatisticsPerGroupInFirstAppearanceOrder) {
  const std::vector<GroupSummary> s = Summarize(Ours());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].group, "box");
  EXPECT_EQ(s[1].group, "peg");
  EXPECT_EQ(s[2].group, "cup");

  const GroupSummary& box = s[0];
  EXPECT_EQ(box.runs, 4);
  EXPECT_EQ(box.found, 3);
  EXPECT_EQ(box.no_plan, 1);
  EXPECT_EQ(box.crashes + box.timeouts + box.errors, 0);
  EXPECT_DOUBLE_EQ(box.success_rate, 0.75);
  ASSERT_TRUE(box.median_time_to_first_plan_s);
  EXPECT_DOUBLE_EQ(*box.median_time_to_first_plan_s, 2.0);
  EXPECT_DOUBLE_EQ(box.p90_time_to_first_plan_s.value_or(-1), 3.6);
  EXPECT_DOUBLE_EQ(box.max_time_to_first_plan_s.value_or(-1), 4.0);
  EXPECT_DOUBLE_EQ(box.median_relocations.value_or(-1), 2.0);
  EXPECT_DOUBLE_EQ(box.median_steps.value_or(-1), 20.0);
  EXPECT_DOUBLE_EQ(box.median_peak_memory_mib, 250.0);  // over all four runs
  EXPECT_DOUBLE_EQ(box.max_peak_memory_mib, 400.0);

  const GroupSummary& peg = s[1];
  EXPECT_EQ(peg.runs, 2);
  EXPECT_EQ(peg.found, 0);
  EXPECT_EQ(peg.crashes, 1);
  EXPECT_EQ(peg.timeouts, 1);
  EXPECT_EQ(peg.success_rate, 0.0);
  EXPECT_FALSE(peg.median_time_to_first_plan_s);
  EXPECT_FALSE(peg.p90_time_to_first_plan_s);
  EXPECT_FALSE(peg.max_time_to_first_plan_s);
  EXPECT_FALSE(peg.median_relocations);
  EXPECT_FALSE(peg.median_steps);
  EXPECT_DOUBLE_EQ(peg.median_peak_memory_mib, 55.0);

  const GroupSummary& cup = s[2];
  EXPECT_EQ(cup.runs, 3);
  EXPECT_EQ(cup.found, 1);
  EXPECT_EQ(cup.errors, 2);
  EXPECT_DOUBLE_EQ(cup.success_rate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(cup.median_time_to_first_plan_s.value_or(-1), 0.5);

  EXPECT_TRUE(Summarize({}).empty());
}

TEST(Summarize, FoundRunsWithoutATimeCountButHaveNoTime) {
  // Another planner's records may leave the time out.
  const std::vector<GroupSummary> s =
      Summarize({MakeRun("x", RunStatus::kFound), MakeRun("x", RunStatus::kFound, 3.0)});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].found, 2);
  EXPECT_DOUBLE_EQ(s[0].median_time_to_first_plan_s.value_or(-1), 3.0);
}

TEST(ReportMarkdown, HasTheTitleAndARowPerGroupAndThePool) {
  const std::string md = ReportMarkdown(Ours(), nullptr, "nightly");
  EXPECT_EQ(md.rfind("# nightly\n", 0), 0u) << md;
  EXPECT_TRUE(Contains(md, "| group | runs | success | median s | p90 s | max s | relocations (median) | crashes | "
                           "timeouts | peak MiB (max) |\n"))
      << md;
  EXPECT_TRUE(Contains(md, "| box | 4 | 75.0 % (3/4) | 2.00 | 3.60 | 4.00 | 2 | 0 | 0 | 400.0 |\n")) << md;
  EXPECT_TRUE(Contains(md, "| peg | 2 | 0.0 % (0/2) | - | - | - | - | 1 | 1 | 60.0 |\n")) << md;
  EXPECT_TRUE(Contains(md, "| cup | 3 | 33.3 % (1/3) | 0.50 | 0.50 | 0.50 | 0 | 0 | 0 | 10.0 |\n")) << md;
  // Pooled: times 0.5, 1, 2, 4; relocations 0, 1, 2, 6.
  EXPECT_TRUE(Contains(md, "| all | 9 | 44.4 % (4/9) | 1.50 | 3.40 | 4.00 | 1.5 | 1 | 1 | 400.0 |\n")) << md;
  EXPECT_LT(md.find("| box |"), md.find("| peg |"));
  EXPECT_LT(md.find("| peg |"), md.find("| cup |"));
  EXPECT_LT(md.find("| cup |"), md.find("| all |"));
  EXPECT_FALSE(Contains(md, "Compared")) << md;
}

TEST(ReportMarkdown, PoolFromSummariesKeepsOnlyWhatPoolsExactly) {
  const std::string md = ReportMarkdown(Summarize(Ours()));
  EXPECT_EQ(md.rfind("# dexplan bench\n", 0), 0u) << md;
  EXPECT_TRUE(Contains(md, "| all | 9 | 44.4 % (4/9) | - | - | 4.00 | - | 1 | 1 | 400.0 |\n")) << md;
  // With one group the pool is that group.
  const std::string one =
      ReportMarkdown(Summarize({MakeRun("a", RunStatus::kFound, 0.05, 1), MakeRun("a", RunStatus::kNoPlan)}));
  EXPECT_TRUE(Contains(one, "| a | 2 | 50.0 % (1/2) | 0.05 | 0.05 | 0.05 | 1 | 0 | 0 | 0.0 |\n")) << one;
  EXPECT_TRUE(Contains(one, "| all | 2 | 50.0 % (1/2) | 0.05 | 0.05 | 0.05 | 1 | 0 | 0 | 0.0 |\n")) << one;
}

TEST(ReportMarkdown, SmallTimesKeepThreeSignificantDigitsAndPipesAreEscaped) {
  const std::string md = ReportMarkdown(std::vector<RunRecord>{MakeRun("a|b", RunStatus::kFound, 0.001234)});
  EXPECT_TRUE(Contains(md, "| a\\|b | 1 | 100.0 % (1/1) | 0.00123 |")) << md;
}

TEST(ReportMarkdown, CompareTableHasBothSetsTheChangeAndTheRatio) {
  const std::vector<RunRecord> theirs = Theirs();
  const std::string md = ReportMarkdown(Ours(), &theirs);
  const auto table = md.find("## Compared");
  ASSERT_NE(table, std::string::npos) << md;
  const std::string compared = md.substr(table);
  EXPECT_TRUE(Contains(compared, "| group | success (ours) | success (theirs) | change | median s (ours) | "
                                 "median s (theirs) | ratio of medians |\n"))
      << compared;
  EXPECT_TRUE(Contains(compared, "| box | 75.0 % (3/4) | 50.0 % (1/2) | +25.0 pp | 2.00 | 4.00 | 0.50 |\n"))
      << compared;
  EXPECT_TRUE(Contains(compared, "| peg | 0.0 % (0/2) | - | - | - | - | - |\n")) << compared;
  EXPECT_TRUE(Contains(compared, "| cup | 33.3 % (1/3) | - | - | 0.50 | - | - |\n")) << compared;
  EXPECT_TRUE(Contains(compared, "| rod | - | 100.0 % (1/1) | - | - | 1.00 | - |\n")) << compared;
  // Pooled: 4/9 against 2/3; medians 1.5 against 2.5.
  EXPECT_TRUE(Contains(compared, "| all | 44.4 % (4/9) | 66.7 % (2/3) | -22.2 pp | 1.50 | 2.50 | 0.60 |\n"))
      << compared;
  EXPECT_LT(compared.find("| cup |"), compared.find("| rod |"));  // theirs-only groups come after ours

  // The summaries' overload gives the same group rows.
  const std::vector<GroupSummary> theirs_summaries = Summarize(theirs);
  const std::string from_summaries = ReportMarkdown(Summarize(Ours()), &theirs_summaries);
  EXPECT_TRUE(Contains(from_summaries, "| box | 75.0 % (3/4) | 50.0 % (1/2) | +25.0 pp | 2.00 | 4.00 | 0.50 |\n"));
  EXPECT_TRUE(Contains(from_summaries, "| rod | - | 100.0 % (1/1) | - | - | 1.00 | - |\n"));
}

TEST(ReportMarkdown, EqualSuccessIsNoChange) {
  const std::vector<RunRecord> theirs = {MakeRun("a", RunStatus::kFound, 2.0)};
  const std::string md = ReportMarkdown(std::vector<RunRecord>{MakeRun("a", RunStatus::kFound, 1.0)}, &theirs);
  EXPECT_TRUE(Contains(md, "| a | 100.0 % (1/1) | 100.0 % (1/1) | 0.0 pp | 1.00 | 2.00 | 0.50 |\n")) << md;
}

TEST(ReportJson, HoldsTheSummaryFieldsWithNullForAbsentValues) {
  const json j = ReportJson(Ours());
  ASSERT_TRUE(j["groups"].is_array());
  ASSERT_EQ(j["groups"].size(), 3u);
  const json& box = j["groups"][0];
  EXPECT_EQ(box["group"], "box");
  EXPECT_EQ(box["runs"], 4);
  EXPECT_EQ(box["found"], 3);
  EXPECT_EQ(box["no_plan"], 1);
  EXPECT_EQ(box["crashes"], 0);
  EXPECT_EQ(box["timeouts"], 0);
  EXPECT_EQ(box["errors"], 0);
  EXPECT_DOUBLE_EQ(box["success_rate"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(box["median_time_to_first_plan_s"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(box["p90_time_to_first_plan_s"].get<double>(), 3.6);
  EXPECT_DOUBLE_EQ(box["max_time_to_first_plan_s"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(box["median_relocations"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(box["median_steps"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(box["median_peak_memory_mib"].get<double>(), 250.0);
  EXPECT_DOUBLE_EQ(box["max_peak_memory_mib"].get<double>(), 400.0);
  EXPECT_TRUE(box["level3"].is_null());  // no run had an optimizer
  EXPECT_EQ(box.size(), 16u);

  const json& peg = j["groups"][1];
  EXPECT_EQ(peg["group"], "peg");
  EXPECT_TRUE(peg["median_time_to_first_plan_s"].is_null());
  EXPECT_TRUE(peg["p90_time_to_first_plan_s"].is_null());
  EXPECT_TRUE(peg["max_time_to_first_plan_s"].is_null());
  EXPECT_TRUE(peg["median_relocations"].is_null());
  EXPECT_TRUE(peg["median_steps"].is_null());
  EXPECT_EQ(peg["crashes"], 1);
  EXPECT_EQ(j["groups"][2]["errors"], 2);

  const json& all = j["all"];
  EXPECT_EQ(all["group"], "all");
  EXPECT_EQ(all["runs"], 9);
  EXPECT_EQ(all["found"], 4);
  EXPECT_DOUBLE_EQ(all["median_time_to_first_plan_s"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(all["p90_time_to_first_plan_s"].get<double>(), 3.4);
  EXPECT_FALSE(j.contains("compare"));

  // Pooled from summaries, the medians are unknown rather than wrong.
  const json from_summaries = ReportJson(Summarize(Ours()));
  EXPECT_EQ(from_summaries["all"]["runs"], 9);
  EXPECT_TRUE(from_summaries["all"]["median_time_to_first_plan_s"].is_null());
  EXPECT_TRUE(from_summaries["all"]["median_peak_memory_mib"].is_null());
  EXPECT_DOUBLE_EQ(from_summaries["all"]["max_time_to_first_plan_s"].get<double>(), 4.0);
  EXPECT_EQ(from_summaries["groups"], j["groups"]);
}

// Two found runs with an optimizer: one kept (its plan twice as fast, a quarter of the accelerations, a larger
// margin), one not kept; and a run without a plan.
std::vector<RunRecord> WithLevel3() {
  RunRecord kept = MakeRun("push", RunStatus::kFound, 1.0);
  kept.total_time_s = 1.0;
  Level3Record l3;
  l3.kept = true;
  l3.seconds = 0.1;
  l3.before = {10.0, 8.0, 4.0, 2.0, 0.1};
  l3.after = TrajectoryRecord{5.0, 2.0, 1.0, 0.5, 0.3};
  kept.level3 = l3;
  RunRecord refused = MakeRun("push", RunStatus::kFound, 2.0);
  refused.total_time_s = 2.0;
  Level3Record l3r;
  l3r.seconds = 0.6;
  l3r.before = {12.0, 1.0, 1.0, std::nullopt, std::nullopt};
  l3r.message = "ceres_trajectory's result fails verification";
  refused.level3 = l3r;
  RunRecord none = MakeRun("push", RunStatus::kNoPlan);
  none.level3 = Level3Record{};
  return {kept, refused, none};
}

TEST(Summarize, Level3CountsKeptPlansAndTheirRatios) {
  const std::vector<GroupSummary> s = Summarize(WithLevel3());
  ASSERT_EQ(s.size(), 1u);
  ASSERT_TRUE(s[0].level3);
  const Level3Summary& l = *s[0].level3;
  EXPECT_EQ(l.runs, 2);  // found runs only
  EXPECT_EQ(l.kept, 1);
  EXPECT_DOUBLE_EQ(*l.median_seconds, 0.35);
  EXPECT_DOUBLE_EQ(*l.median_time_share, 0.2);  // 0.1 of 1 s and 0.6 of 2 s
  EXPECT_DOUBLE_EQ(*l.median_execution_before_s, 11.0);
  EXPECT_DOUBLE_EQ(*l.median_execution_after_s, 5.0);
  EXPECT_DOUBLE_EQ(*l.median_execution_ratio, 0.5);  // the kept plan only
  EXPECT_DOUBLE_EQ(*l.median_linear_acceleration_ratio, 0.25);
  EXPECT_DOUBLE_EQ(*l.median_angular_acceleration_ratio, 0.25);
  EXPECT_DOUBLE_EQ(*l.median_joint_acceleration_ratio, 0.25);
  EXPECT_EQ(l.margins_compared, 1);
  EXPECT_EQ(l.margins_larger, 1);
  EXPECT_FALSE(Summarize(Ours())[0].level3);
}

TEST(ReportMarkdown, HasALevel3TableWhereRunsHadAnOptimizer) {
  const std::string md = ReportMarkdown(WithLevel3());
  EXPECT_NE(md.find("## Level 3"), std::string::npos) << md;
  EXPECT_NE(md.find("| push | 2 | 50.0 % (1/2) |"), std::string::npos) << md;
  EXPECT_EQ(ReportMarkdown(Ours()).find("## Level 3"), std::string::npos);
  const json j = ReportJson(WithLevel3());
  EXPECT_EQ(j["groups"][0]["level3"]["kept"], 1);
  EXPECT_DOUBLE_EQ(j["groups"][0]["level3"]["median_execution_ratio"].get<double>(), 0.5);
}

TEST(RunRecord, Level3RoundTripsThroughJson) {
  const std::vector<RunRecord> runs = WithLevel3();
  for (const RunRecord& r : runs) {
    const RunRecord back = RunRecordFromJson(RunRecordToJson(r), "test");
    ASSERT_EQ(back.level3.has_value(), r.level3.has_value());
    EXPECT_EQ(back.level3->kept, r.level3->kept);
    EXPECT_EQ(back.level3->message, r.level3->message);
    EXPECT_DOUBLE_EQ(back.level3->before.execution_s, r.level3->before.execution_s);
    EXPECT_EQ(back.level3->before.joint_acceleration, r.level3->before.joint_acceleration);
    ASSERT_EQ(back.level3->after.has_value(), r.level3->after.has_value());
    if (r.level3->after) {
      EXPECT_EQ(back.level3->after->min_cone_margin_rad, r.level3->after->min_cone_margin_rad);
    }
  }
  EXPECT_THROW(RunRecordFromJson(json{{"id", "a/1"}, {"group", "a"}, {"task", "t"}, {"seed", 1}, {"status", "found"},
                                      {"level3", "fast"}},
                                 "results.jsonl:3"),
               InputError);
}

TEST(ReportJson, CompareEntries) {
  const std::vector<RunRecord> theirs = Theirs();
  const json j = ReportJson(Ours(), &theirs);
  ASSERT_EQ(j["compare"].size(), 4u);
  const json& box = j["compare"][0];
  EXPECT_EQ(box["group"], "box");
  EXPECT_DOUBLE_EQ(box["success_rate_ours"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(box["success_rate_theirs"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(box["success_change"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(box["median_ours"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(box["median_theirs"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(box["median_ratio"].get<double>(), 0.5);
  const json& rod = j["compare"][3];
  EXPECT_EQ(rod["group"], "rod");
  EXPECT_TRUE(rod["success_rate_ours"].is_null());
  EXPECT_TRUE(rod["success_change"].is_null());
  EXPECT_TRUE(rod["median_ratio"].is_null());
  EXPECT_DOUBLE_EQ(rod["median_theirs"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["compare_all"]["median_ratio"].get<double>(), 0.6);
  EXPECT_NEAR(j["compare_all"]["success_change"].get<double>(), 4.0 / 9.0 - 2.0 / 3.0, 1e-12);
}

// A minimal well-formedness check: tags nest and close, and every & starts an entity.
std::string XmlProblem(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '&') {
      const auto end = xml.find(';', i);
      const std::string entity = end == std::string::npos ? "" : xml.substr(i, end - i + 1);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" && entity != "&apos;") {
        return "bad entity at " + std::to_string(i);
      }
    }
    if (xml[i] == '>') return "stray > at " + std::to_string(i);
    if (xml[i] != '<') continue;
    const auto end = xml.find('>', i);
    if (end == std::string::npos) return "unclosed tag at " + std::to_string(i);
    const std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return "< inside a tag at " + std::to_string(i);
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "mismatched </" + tag.substr(1) + ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
    i = end;
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

// The points of the n-th polyline, as (x, y) pairs.
std::vector<std::pair<double, double>> Points(const std::string& svg, std::size_t n) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= n; ++i) at = svg.find("<polyline", at + 1);
  const auto start = svg.find("points=\"", at) + 8;
  std::istringstream in(svg.substr(start, svg.find('"', start) - start));
  std::vector<std::pair<double, double>> points;
  double x = 0, y = 0;
  char comma = 0;
  while (in >> x >> comma >> y) points.emplace_back(x, y);
  return points;
}

TEST(SuccessCurveSvg, OnePolylinePerGroupAndALegend) {
  std::vector<RunRecord> records = Ours();
  records.push_back(MakeRun("<&>", RunStatus::kNoPlan));
  const std::string svg = SuccessCurveSvg(records, "a \"title\" & more");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  EXPECT_EQ(Count(svg, "<polyline"), 4u) << svg;
  EXPECT_TRUE(Contains(svg, "fill=\"white\"")) << svg;
  EXPECT_TRUE(Contains(svg, "a &quot;title&quot; &amp; more")) << svg;
  EXPECT_TRUE(Contains(svg, "&lt;&amp;&gt; (0.0 %)")) << svg;  // a group without found runs still has its entry
  EXPECT_FALSE(Contains(svg, "<&>"));
  EXPECT_TRUE(Contains(svg, ">box (75.0 %)<")) << svg;
  EXPECT_TRUE(Contains(svg, ">cup (33.3 %)<")) << svg;
  // Distinct colours for the first groups.
  EXPECT_TRUE(Contains(svg, "stroke=\"#1f77b4\""));
  EXPECT_TRUE(Contains(svg, "stroke=\"#ff7f0e\""));
  // The fastest plan is 0.5 s, the budget 10 s: the axis runs from 0.1 to 10.
  EXPECT_TRUE(Contains(svg, ">0.1</text>")) << svg;
  EXPECT_TRUE(Contains(svg, ">10</text>")) << svg;
  EXPECT_FALSE(Contains(svg, ">0.01</text>")) << svg;
  EXPECT_FALSE(Contains(svg, ">100</text>")) << svg;
}

TEST(SuccessCurveSvg, CurvesStepUpToEachGroupsSuccessRate) {
  const std::string svg = SuccessCurveSvg(Ours());
  const auto box = Points(svg, 0);  // 1, 2 and 4 s of 4 runs
  ASSERT_EQ(box.size(), 8u) << svg;
  const auto peg = Points(svg, 1);  // nothing found: flat at 0
  ASSERT_EQ(peg.size(), 2u);
  EXPECT_EQ(peg.front().second, peg.back().second);
  const double zero = peg.front().second, left = box.front().first, right = box.back().first;
  EXPECT_EQ(box.front().second, zero);
  EXPECT_EQ(peg.front().first, left);
  EXPECT_EQ(peg.back().first, right);
  EXPECT_GT(right, left);
  // Rising by a quarter of the height at each of the three times, flat between them, ending at 75 %.
  const double top = zero - (zero - box[2].second) * 4;  // the y of 100 %
  EXPECT_NEAR(box.back().second, zero + 0.75 * (top - zero), 0.1);
  for (std::size_t i = 1; i + 1 < box.size(); i += 2) {
    EXPECT_EQ(box[i].first, box[i + 1].first);          // vertical
    EXPECT_NEAR(box[i].second - box[i + 1].second, (zero - top) / 4, 0.1);
  }
  // 1, 2 and 4 s on a log axis: equal spacing.
  EXPECT_NEAR(box[3].first - box[1].first, box[5].first - box[3].first, 0.15);
}

TEST(SuccessCurveSvg, EmptyAndManyGroupsStayValid) {
  const std::string empty = SuccessCurveSvg({});
  EXPECT_EQ(XmlProblem(empty), "") << empty;
  EXPECT_EQ(Count(empty, "<polyline"), 0u);
  std::vector<RunRecord> many;
  for (int i = 0; i < 25; ++i) many.push_back(MakeRun("g" + std::to_string(i), RunStatus::kFound, 0.01 * (i + 1)));
  const std::string svg = SuccessCurveSvg(many);
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  EXPECT_EQ(Count(svg, "<polyline"), 25u);
  EXPECT_TRUE(Contains(svg, "stroke-dasharray"));  // colours repeat, so dashes tell groups apart
}

TEST(WriteReport, WritesTheThreeFilesIntoANewFolder) {
  const fs::path dir = fs::temp_directory_path() / ("dexplan_report_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path folder = dir / "nested" / "report";
  const std::vector<RunRecord> ours = Ours(), theirs = Theirs();
  WriteReport(ours, &theirs, folder.string(), "weekly");
  auto read = [&](const char* name) {
    std::ifstream in(folder / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  // The tables, then a line per group linking each run's plan page (runs without one by seed and status).
  const std::string markdown = read("report.md");
  const std::string tables = ReportMarkdown(ours, &theirs, "weekly");
  EXPECT_EQ(markdown.substr(0, tables.size()), tables);
  EXPECT_NE(markdown.find("\n## Runs\n"), std::string::npos) << markdown;
  const std::size_t peg = markdown.find("\n- peg: ");
  ASSERT_NE(peg, std::string::npos) << markdown;
  const std::string peg_line = markdown.substr(peg + 1, markdown.find('\n', peg + 1) - peg - 1);
  EXPECT_NE(peg_line.find(" (crash)"), std::string::npos) << peg_line;
  EXPECT_NE(peg_line.find(" (timeout)"), std::string::npos) << peg_line;
  EXPECT_EQ(read("success.svg"), SuccessCurveSvg(ours, "weekly"));
  const std::string report = read("report.json");
  EXPECT_EQ(json::parse(report), ReportJson(ours, &theirs));
  EXPECT_EQ(report.rfind("{\n  \"", 0), 0u) << report;  // pretty, 2-space indent
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    ++files;
    (void)entry;
  }
  EXPECT_EQ(files, 3u);  // no temporary files left
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dexplan::bench
