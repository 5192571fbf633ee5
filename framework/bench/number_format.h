#pragma once
/// @file
/// Internal to framework/bench: locale-independent number formatting for the reports and the SVG plot (printf
/// would follow a "," decimal locale).

#include <string>

namespace dexplan::bench {

/// `decimals` digits after the point, never "-0.0"; "-" when the number does not fit.
std::string Fixed(double v, int decimals);

/// At most `digits` significant digits, as printf's %g; "-" when the number does not fit.
std::string General(double v, int digits);

}  // namespace dexplan::bench
