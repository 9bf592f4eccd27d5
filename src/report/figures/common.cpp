#include "report/figures/common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "plot/markup.hpp"

namespace quartic::report::detail {

std::vector<double> merged(std::vector<double> a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

std::vector<double> sampled(const std::vector<double>& x, const std::function<double(double)>& f) {
    std::vector<double> y;
    y.reserve(x.size());
    for (double v : x) y.push_back(f(v));
    return y;
}

namespace {

// "⁻¹²" for -12: Unicode superscripts, which DejaVu Serif covers.
std::string superscript(int n) {
    static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string s = n < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
    return s;
}

}  // namespace

std::string number_text(double x, bool plus_sign) {
    if (x == 0) return "0";
    std::string s = fmt::format("{}", std::abs(x));  // the shortest text that reads back as x
    if (const auto e = s.find('e'); e != std::string::npos) {
        const std::string mantissa = s.substr(0, e);
        const int exponent = std::stoi(s.substr(e + 1));
        s = (mantissa == "1" ? "" : mantissa + "×") + "10" + superscript(exponent);
    }
    if (x < 0) return plot::minus_sign + s;
    return plus_sign ? "+" + s : s;
}

std::string sign_text(int s) { return s > 0 ? "+1" : s < 0 ? plot::minus_sign + "1" : "0"; }

std::string archetype_text(core::Archetype a) {
    return fmt::format("({}, {})", sign_text(a.sigma), sign_text(a.gamma));
}

std::string symbol(const std::string& name, bool markup) {
    return markup ? plot::italic(name) : name;
}

std::string indexed(const std::string& name, int index, bool markup, double font_pt) {
    static const char* subscripts[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
    if (markup) return plot::italic(name) + plot::sub(std::to_string(index), font_pt);
    return name + subscripts[index % 10];
}

std::string potential_text(const core::Quartic& u, bool backbone, bool markup, double font_pt) {
    if (backbone) return archetype_text(core::archetype_of(u));
    return fmt::format("{} = {}, {} = {}", indexed("c", 4, markup, font_pt), number_text(u.c4),
                       indexed("c", 2, markup, font_pt), number_text(u.c2));
}

plot::Figure make_figure(const Experiment& e, const plot::Style& style, int rows, int cols,
                         int used) {
    plot::Figure fig(rows, cols, e.figure.width_in, e.figure.height_in);
    fig.dpi = e.figure.dpi;
    fig.style = style;
    fig.suptitle = plot::escape_markup(e.figure.title);
    for (std::size_t p = std::size_t(std::max(used, 0)); p < fig.panels.size(); ++p)
        fig.panels[p].visible = false;
    return fig;
}

Grid grid_for(int n, int columns) {
    const int cols = std::clamp(n, 1, std::max(columns, 1));
    return {(std::max(n, 1) + cols - 1) / cols, cols};
}

double max_abs_difference(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size()) throw std::logic_error("max_abs_difference: sizes differ");
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

namespace {

// RK4 at the times (ordered by |t|) up to the last one it reaches with a finite state.
// rk4_quartic refuses a run that leaves the doubles, so the reachable prefix is found by
// bisection: each attempt integrates only up to its own last |t|.
core::Trajectory1D finite_rk4(const core::Quartic& u, double x0, double v0,
                              const std::vector<double>& by_magnitude, double dt) {
    const auto attempt = [&](std::size_t n) {
        std::vector<double> t(by_magnitude.begin(), by_magnitude.begin() + std::ptrdiff_t(n));
        std::sort(t.begin(), t.end());
        return core::rk4_quartic(u, x0, v0, t, dt);
    };
    try {
        return attempt(by_magnitude.size());
    } catch (const core::DomainError&) {
        std::size_t ok = 0, fails = by_magnitude.size();
        while (fails - ok > 1) {
            const std::size_t mid = ok + (fails - ok) / 2;
            try {
                attempt(mid);
                ok = mid;
            } catch (const core::DomainError&) {
                fails = mid;
            }
        }
        return attempt(ok);
    }
}

}  // namespace

Comparison compare_with_rk4(const core::Quartic& u, double x0, double v0, std::vector<double> times,
                            double dt, const std::function<double(double)>& solution) {
    std::sort(times.begin(), times.end(),
              [](double a, double b) { return std::abs(a) < std::abs(b); });
    times.erase(std::unique(times.begin(), times.end()), times.end());
    Comparison c;
    c.rk4 = finite_rk4(u, x0, v0, times, dt);
    c.t = c.rk4.t;
    c.reference = sampled(c.t, solution);
    c.max_error = max_abs_difference(c.reference, c.rk4.x);
    c.runaway_after = std::numeric_limits<double>::quiet_NaN();
    if (c.t.size() < times.size()) {
        c.max_error = std::numeric_limits<double>::infinity();
        c.runaway_after = std::abs(times[c.t.size()]);
    }
    return c;
}

Samples rk4_at(const Comparison& c, const std::vector<double>& times) {
    Samples s;
    for (double t : times) {
        const auto it = std::lower_bound(c.t.begin(), c.t.end(), t);
        if (it == c.t.end() || *it != t) continue;
        s.t.push_back(t);
        s.x.push_back(c.rk4.x[std::size_t(it - c.t.begin())]);
    }
    return s;
}

Json cases_data(Json::Object head, int samples, int markers, double tolerance, Json cases) {
    Json data = Json::object(std::move(head));
    data.set("samples", samples);
    data.set("markers", markers);
    data.set("tolerance", tolerance);
    data.set("cases", std::move(cases));
    return data;
}

Json state_json(double x0, double v0) { return Json::object({{"x0", x0}, {"v0", v0}}); }

}  // namespace quartic::report::detail
