#pragma once
// Numbers for people (docs/GUI.md "Numbers"): the GUI's readouts, verdict and
// status bar. Qt-free. No result is ever "-0", "-0.00" or "1.0000000000e-11".
#include <string>

namespace kneering::state {

// Fixed notation with `decimals` decimals; a value that rounds to zero is
// "0.000" (never "-0.000").
std::string format_fixed(double v, int decimals);

// `sig` significant digits (1..15) in fixed notation ("0.0620", "12.4", "1240")
// while 1e-3 <= |v| < 1e6, else a short exponent ("7.44e-5", "3.1e7"); zero is
// "0". Trailing zeros are kept: they say how precise the number is. Not finite: "∞", "−∞", "nan".
std::string format_sig(double v, int sig);

// v, or 0 where |v| < resolution: solver noise (a twisting moment of 1e-12
// N·mm at theta = 0) is shown as the zero it is, not as "-1.192e-12".
inline double zero_below(double v, double resolution) { return v < resolution && v > -resolution ? 0.0 : v; }
// |M_t R/(E I33)| below this is the ring solver's noise (residuals ~1e-11):
// the overlay and the readouts show the twist as 0.
constexpr double kTwistNoise = 1e-9;

// A residual or tolerance: two significant digits, short exponent ("3.2e-11");
// values in [1e-3, 1e3) in fixed notation as format_sig.
std::string format_residual(double v);

// A value with an SI prefix chosen so the number lies in [1, 1000):
// format_si(0.0123, "s", 3) = "12.3 ms", format_si(1.2, "s", 2) = "1.2 s".
// Prefixes from n to G; outside, format_sig with the bare unit.
std::string format_si(double v, const std::string& unit, int sig);

// Non-breaking spaces around "=", "≤", "≥" and before units, so that a line
// wraps between expressions ("n_y = 2.3 at θ = 40°; …"), never inside one;
// a word joiner after an opening "|" keeps "|Δf_n|" whole.
std::string keep_expressions_together(const std::string& text);

// Wraps plain text at spaces into lines of at most `width` characters (code
// points); a word longer than width stays whole on its own line. Existing
// line breaks are kept.
std::string wrap_lines(const std::string& text, int width);

}  // namespace kneering::state
