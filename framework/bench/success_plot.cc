#include "dexplan/bench/report.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "number_format.h"

namespace dexplan::bench {

namespace {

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

std::string SuccessCurveSvg(const std::vector<RunRecord>& records, const std::string& title) {
  const std::vector<Curve> curves = Curves(records);
  // Plain variables, not a structured binding: the lambdas below use them (C++17 cannot capture a binding).
  const auto range = TimeRange(records, curves);
  const double low = range.first, high = range.second;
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

}  // namespace dexplan::bench
