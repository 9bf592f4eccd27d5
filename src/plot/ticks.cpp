// SPDX-License-Identifier: BSD-3-Clause
#include "plot/ticks.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

#include "plot/error.hpp"
#include "plot/markup.hpp"

namespace quartic::plot {
namespace {

constexpr double slack = 1e-9;  // relative to a step: a tick this close to an end counts

// m × 10^k correctly rounded (the double nearest the decimal), via the decimal string.
double decimal(long m, int k) {
    const std::string text = fmt::format("{}e{}", m, k);
    double x = 0;
    std::from_chars(text.data(), text.data() + text.size(), x);
    return x;
}

void check_range(const char* who, double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi))
        throw Error(fmt::format("plot::{}: bad range [{}, {}]", who, lo, hi));
}

struct IndexRange {
    long first, last;
    long count() const { return last - first + 1; }
};

IndexRange multiples_inside(double lo, double hi, double step) {
    return {static_cast<long>(std::ceil(lo / step - slack)),
            static_cast<long>(std::floor(hi / step + slack))};
}

std::vector<double> multiples(double lo, double hi, TickStep step) {
    const IndexRange r = multiples_inside(lo, hi, step.value());
    std::vector<double> out;
    for (long i = r.first; i <= r.last; ++i) out.push_back(step.multiple(i));
    return out;
}

int floor_log10(double x) { return static_cast<int>(std::floor(std::log10(x) + 1e-12)); }

bool is_power_of_ten(double v) {
    const int k = static_cast<int>(std::lround(std::log10(v)));
    return std::abs(v - decimal(1, k)) <= slack * v;
}

std::string minus_for_hyphen(std::string text) {
    if (!text.empty() && text.front() == '-') text.replace(0, 1, minus_sign);
    return text;
}

std::string strip_zeros(std::string text) {
    if (text.find('.') == std::string::npos) return text;
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
    return text;
}

std::string fixed(double value, int decimals) {
    return minus_for_hyphen(strip_zeros(fmt::format("{:.{}f}", value, decimals)));
}

std::string power_of_ten(int k, double font_pt) {
    return "10" + sup(minus_for_hyphen(std::to_string(k)), font_pt);
}

}  // namespace

double TickStep::value() const { return decimal(mantissa, exponent); }

double TickStep::multiple(long i) const { return decimal(i * mantissa, exponent); }

TickStep nice_step(double lo, double hi, int max_ticks) {
    check_range("nice_step", lo, hi);
    if (max_ticks < 2 || !(lo < hi))
        throw Error(
            fmt::format("plot::nice_step: need lo < hi and max_ticks >= 2, got [{}, {}], {}", lo,
                        hi, max_ticks));
    static constexpr std::array<long, 4> mantissas{10, 20, 25, 50};
    // Start a decade below any step that could give max_ticks ticks, then widen.
    for (int e = floor_log10((hi - lo) / max_ticks) - 2;; ++e) {
        for (long m : mantissas) {
            const TickStep step{m, e};
            if (multiples_inside(lo, hi, step.value()).count() <= max_ticks) return step;
        }
    }
}

std::vector<double> linear_ticks(double lo, double hi, int max_ticks) {
    check_range("linear_ticks", lo, hi);
    if (lo == hi) return {lo};
    return multiples(lo, hi, nice_step(lo, hi, max_ticks));
}

std::vector<double> linear_minor_ticks(double lo, double hi, TickStep major) {
    check_range("linear_minor_ticks", lo, hi);
    const long divisions = major.mantissa == 20 ? 4 : 5;
    const TickStep minor{major.mantissa / divisions, major.exponent};
    const IndexRange r = multiples_inside(lo, hi, minor.value());
    std::vector<double> out;
    for (long i = r.first; i <= r.last; ++i)
        if (i % divisions != 0) out.push_back(minor.multiple(i));
    return out;
}

namespace {
IndexRange decades_inside(double lo, double hi) {
    return {static_cast<long>(std::ceil(std::log10(lo) - slack)),
            static_cast<long>(std::floor(std::log10(hi) + slack))};
}

long stride_count(IndexRange decades, long stride) {
    long n = 0;
    for (long k = decades.first; k <= decades.last; ++k)
        if (k % stride == 0) ++n;
    return n;
}

void check_log_range(const char* who, double lo, double hi) {
    check_range(who, lo, hi);
    if (!(lo > 0) || !(lo < hi))
        throw Error(
            fmt::format("plot::{}: a log axis needs 0 < lo < hi, got [{}, {}]", who, lo, hi));
}
}  // namespace

int decade_stride(double lo, double hi, int max_ticks) {
    check_log_range("decade_stride", lo, hi);
    const IndexRange decades = decades_inside(lo, hi);
    long stride = 1;
    while (stride_count(decades, stride) > std::max(max_ticks, 2)) ++stride;
    return static_cast<int>(stride);
}

std::vector<double> log_ticks(double lo, double hi, int max_ticks) {
    check_log_range("log_ticks", lo, hi);
    const IndexRange decades = decades_inside(lo, hi);
    std::vector<double> out;
    if (decades.count() >= 2) {
        const long stride = decade_stride(lo, hi, max_ticks);
        for (long k = decades.first; k <= decades.last; ++k)
            if (k % stride == 0) out.push_back(decimal(1, static_cast<int>(k)));
        return out;
    }
    for (long k = decades.first - 1; k <= decades.last; ++k)
        for (long m : {1L, 2L, 5L}) {
            const double v = decimal(m, static_cast<int>(k));
            if (v >= lo * (1 - slack) && v <= hi * (1 + slack)) out.push_back(v);
        }
    if (out.size() >= 2) return out;
    return linear_ticks(lo, hi, max_ticks);
}

std::vector<double> log_minor_ticks(double lo, double hi, const std::vector<double>& majors) {
    check_log_range("log_minor_ticks", lo, hi);
    long stride = 1;
    if (majors.size() >= 2 && is_power_of_ten(majors[0]) && is_power_of_ten(majors[1]))
        stride = std::lround(std::log10(majors[1] / majors[0]));
    const IndexRange decades = decades_inside(lo, hi);
    auto inside = [&](double v) { return v >= lo * (1 - slack) && v <= hi * (1 + slack); };
    auto is_major = [&](double v) {
        for (double m : majors)
            if (std::abs(v - m) <= slack * v) return true;
        return false;
    };
    std::vector<double> out;
    if (stride > 1) {
        for (long k = decades.first; k <= decades.last; ++k)
            if (k % stride != 0) out.push_back(decimal(1, static_cast<int>(k)));
        return out;
    }
    for (long k = decades.first - 1; k <= decades.last; ++k)
        for (long m = 2; m <= 9; ++m) {
            const double v = decimal(m, static_cast<int>(k));
            if (inside(v) && !is_major(v)) out.push_back(v);
        }
    return out;
}

int tick_decimals(double step) {
    step = std::abs(step);
    if (!(step > 0) || !std::isfinite(step)) return 0;
    for (int d = 0; d < 20; ++d) {
        const double scaled = step * std::pow(10.0, d);
        if (std::abs(scaled - std::round(scaled)) <= 1e-6 * scaled) return d;
    }
    return 20;
}

namespace {

bool is_zero_tick(double value, double step) {
    return value == 0 || std::abs(value) <= slack * std::abs(step);
}

bool plain_form(double largest, double step) { return largest < 1e6 && tick_decimals(step) <= 4; }

// The mantissa of value = m × 10^k, with the decimals the step needs.
std::string mantissa(double value, double step, int k) {
    return fixed(value / decimal(1, k), std::min(tick_decimals(step / decimal(1, k)), 6));
}

std::string scientific(double value, double step, int k, double font_pt) {
    return mantissa(value, step, k) + "\u00d7" + power_of_ten(k, font_pt);
}

}  // namespace

std::string format_linear_tick(double value, double step, double font_pt) {
    if (is_zero_tick(value, step)) return "0";
    if (plain_form(std::abs(value), step)) return fixed(value, tick_decimals(step));
    const int k = floor_log10(std::abs(value));
    const std::string m = mantissa(value, step, k);
    if (m == "1") return power_of_ten(k, font_pt);
    if (m == minus_sign + "1") return minus_sign + power_of_ten(k, font_pt);
    return scientific(value, step, k, font_pt);
}

std::vector<std::string> format_linear_ticks(const std::vector<double>& ticks, double step,
                                             double font_pt) {
    double largest = 0;
    for (double v : ticks) largest = std::max(largest, std::abs(v));
    std::vector<std::string> out;
    const bool plain = largest == 0 || plain_form(largest, step);
    const int k = plain ? 0 : floor_log10(largest);
    for (double v : ticks) {
        if (is_zero_tick(v, step))
            out.emplace_back("0");
        else
            out.push_back(plain ? fixed(v, tick_decimals(step)) : scientific(v, step, k, font_pt));
    }
    return out;
}

std::string format_log_tick(double value, double font_pt) {
    if (value > 0 && is_power_of_ten(value))
        return power_of_ten(static_cast<int>(std::lround(std::log10(value))), font_pt);
    return format_linear_tick(value, value, font_pt);
}

}  // namespace quartic::plot
