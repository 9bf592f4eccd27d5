// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Tick placement and tick labels as pure functions of a data range, after matplotlib's
// ticker.py (MaxNLocator, AutoMinorLocator, LogLocator): no canvas, no fonts.
//
//   linear_ticks(0, 1, 7)        -> {0, 0.2, 0.4, 0.6, 0.8, 1}
//   log_ticks(1e-3, 10, 8)       -> {1e-3, 1e-2, 0.1, 1, 10}
//   format_linear_tick(-0.5, .5) -> "−0.5"
//
// Tick values are computed as (integer × mantissa) / 10^k so that 0.3 is the double
// nearest 3/10 (what the literal 0.3 is), not 3 × 0.1.
#include <string>
#include <vector>

namespace quartic::plot {

// A tick step m × 10^e with m ∈ {1, 2, 2.5, 5}, kept as an integer mantissa
// (10, 20, 25, 50) and a decimal exponent so that multiples are exact decimals.
struct TickStep {
    long mantissa = 10;  // 10, 20, 25 or 50
    int exponent = -1;   // step = mantissa × 10^exponent
    double value() const;
    double multiple(long i) const;  // i × step, correctly rounded
    bool operator==(const TickStep&) const = default;
};

// The smallest nice step giving at most max_ticks multiples inside [lo, hi]
// (max_ticks >= 2, lo < hi, both finite; throws Error otherwise).
TickStep nice_step(double lo, double hi, int max_ticks);

// The multiples of nice_step(lo, hi, max_ticks) inside [lo, hi]. For lo == hi: {lo}.
std::vector<double> linear_ticks(double lo, double hi, int max_ticks = 7);

// Minor ticks between (and beyond) the majors of step `major`: 5 subdivisions for
// m ∈ {1, 2.5, 5}, 4 for m = 2 (AutoMinorLocator). Majors are excluded.
std::vector<double> linear_minor_ticks(double lo, double hi, TickStep major);

// Major ticks of a log axis on [lo, hi] (0 < lo < hi): the decades 10^k inside, every
// `decade_stride(lo, hi, max_ticks)`-th one (exponents divisible by the stride); when
// fewer than two decades fall inside, {1, 2, 5} × 10^k instead.
std::vector<double> log_ticks(double lo, double hi, int max_ticks = 8);
int decade_stride(double lo, double hi, int max_ticks);

// Minor ticks of a log axis: {2..9} × 10^k inside [lo, hi] when the decade stride is 1,
// else the skipped decades. Values already in `majors` are left out.
std::vector<double> log_minor_ticks(double lo, double hi, const std::vector<double>& majors);

// Decimal places that multiples of `step` need: 0 for 1, 2, 5, 10; 1 for 0.5 and 2.5;
// 2 for 0.25.
int tick_decimals(double step);

// The shortest clean decimal for a tick of a linear axis with this step: trailing zeros
// dropped, U+2212 for negatives, "0" never "−0". Very large or very small values
// (|v| >= 1e6, or more than 4 decimals needed) become "m×10^k" markup, the exponent a
// superscript span sized for font_pt.
std::string format_linear_tick(double value, double step, double font_pt = 10);

// Labels for all the ticks of a linear axis, as format_linear_tick writes each when the
// plain form serves; when it does not, every label uses the exponent of the largest tick,
// "m×10^k" with the same k (1×10⁻⁵, 0.5×10⁻⁵, 0, ...), so that the labels line up.
std::vector<std::string> format_linear_ticks(const std::vector<double>& ticks, double step,
                                             double font_pt = 10);

// A log-axis tick: exact powers of ten as "10" + superscript exponent (10⁰, 10¹,
// 10⁻³), other values as the shortest decimal.
std::string format_log_tick(double value, double font_pt = 10);

}  // namespace quartic::plot
