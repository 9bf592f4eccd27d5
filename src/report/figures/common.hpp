#pragma once
// Shared pieces of the figure builders (internal to src/report/figures): sample grids,
// the (σ, γ) and energy text of titles and metric names, the figure frame an experiment
// asks for, and comparisons of a drawn solution with its RK4 reference.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/rk4.hpp"
#include "core/taxonomy.hpp"
#include "plot/figure.hpp"
#include "report/experiment.hpp"
#include "report/figures/built_figure.hpp"

namespace quartic::report::detail {

// The union of two sample grids, sorted, without repeats.
std::vector<double> merged(std::vector<double> a, const std::vector<double>& b);

// f at every x.
std::vector<double> sampled(const std::vector<double>& x, const std::function<double(double)>& f);

// Text that is both valid Pango markup and plain Unicode (metric names, JSON) unless it
// says otherwise. Numbers are the shortest text that reads back as the double, with
// U+2212 for minus and ×10ⁿ for exponents:
//   number_text(-0.25) == "−0.25", number_text(0.5, true) == "+0.5",
//   number_text(0.4999999) == "0.4999999", number_text(-2.5e-8) == "−2.5×10⁻⁸",
//   number_text(1e-8) == "10⁻⁸".
std::string number_text(double x, bool plus_sign = false);
std::string sign_text(int s);                   // "+1", "−1", "0"
std::string archetype_text(core::Archetype a);  // "(+1, −1)"

// A symbol in italics for markup, plain for text: symbol("ε", true) == "<i>ε</i>".
std::string symbol(const std::string& name, bool markup);

// A symbol with a one-digit index: italic with a sub() span for markup drawn at font_pt
// points, "x₀" with a Unicode subscript for plain text.
std::string indexed(const std::string& name, int index, bool markup, double font_pt);

// "(+1, −1)" for a backbone potential, "c₄ = 0.5, c₂ = −1" for a physical one.
std::string potential_text(const core::Quartic& u, bool backbone, bool markup, double font_pt);

// The figure of an experiment: its size, dpi, style, and its title above the panels.
// Panels past `used` (of rows × cols) are hidden.
plot::Figure make_figure(const Experiment& e, const plot::Style& style, int rows, int cols,
                         int used);

// Rows and columns of a grid of n panels, at most `columns` wide.
struct Grid {
    int rows = 1;
    int cols = 1;
};
Grid grid_for(int n, int columns);

// max |a[i] - b[i]|.
double max_abs_difference(std::span<const double> a, std::span<const double> b);

// A drawn solution against its RK4 reference at the same times.
struct Comparison {
    std::vector<double> t;          // every sample compared, ascending
    std::vector<double> reference;  // the drawn solution there
    core::Trajectory1D rk4;         // RK4 there
    double max_error = 0;           // max |reference - rk4.x|; +inf when RK4 ran away
    // The first |t| at which RK4 was no longer finite (an unbound motion it followed off
    // to infinity, e.g. off the (-1,+1) separatrix); NaN when it stayed finite. Samples
    // from there on are not compared.
    double runaway_after = 0;
};

// RK4 from (x0, v0) at every time of `times` (any order), compared with `solution`.
Comparison compare_with_rk4(const core::Quartic& u, double x0, double v0, std::vector<double> times,
                            double dt, const std::function<double(double)>& solution);

// The RK4 values of `c` at those of `times` that it compared.
struct Samples {
    std::vector<double> t, x;
};
Samples rk4_at(const Comparison& c, const std::vector<double>& times);

// The NAME.json data of a figure with cases: `head` (the kind's own settings), then
// samples, markers, tolerance and the cases.
Json cases_data(Json::Object head, int samples, int markers, double tolerance, Json cases);

// {"x0": .., "v0": ..}.
Json state_json(double x0, double v0);

}  // namespace quartic::report::detail
