// SPDX-License-Identifier: BSD-3-Clause
// kind: wick_pairs (kinds/wick_pairs/): the drawn images against the real-time
// Fourier series continued to imaginary time (Σ c_n cosh(nΩ0τ), Σ s_n sinh(nΩ0τ): the
// spectrum's own route, not the Jacobi functions the builder draws), the RK4 dots, the
// asymptotes at τ*, the spectra against e^{-ωτ*}, and the JSON against the mpmath table
// tests/data/wick/wick_images.csv.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "core/spectral.hpp"
#include "core/wick.hpp"
#include "figures/figure_checks.hpp"
#include "plot/layout_check.hpp"
#include "plot/markup.hpp"
#include "plot/style.hpp"
#include "../../../core/reference_table.hpp"

using namespace quartic;
using namespace quartic::report;
using quartic::report::test::artists_of;
using quartic::report::test::build;

namespace {

double number(const Json& j, const char* key) {
    const Json* v = j.find(key);
    REQUIRE(v);
    return std::get<double>(v->variant());
}
const Json::Array& array(const Json& j, const char* key) {
    const Json* v = j.find(key);
    REQUIRE(v);
    return std::get<Json::Array>(v->variant());
}

// q(iτ) (cosine series) or -i q(iτ) (sine series) from the real-time coefficients,
// summed while the terms matter; converges for |τ| < τ*.
double series_image(const core::SpectralParams& p, double tau) {
    double sum = p.dc;
    for (const core::Harmonic& h : core::harmonics(p, 0)) {
        const double x = h.n * p.Omega0 * tau;
        sum += h.coefficient * (h.kind == core::Kind::cos ? std::cosh(x) : std::sinh(x));
    }
    return sum;
}

// q(t) (cosine series) or q(t) (sine series) from the same coefficients in real time.
double series_real(const core::SpectralParams& p, double t) {
    double sum = p.dc;
    for (const core::Harmonic& h : core::harmonics(p, 0)) {
        const double x = h.n * p.Omega0 * t;
        sum += h.coefficient * (h.kind == core::Kind::cos ? std::cos(x) : std::sin(x));
    }
    return sum;
}

// The row of the mpmath table at (regime, ε): τ* and the decay rate Ω0 τ*.
struct TableRow {
    double tau_star = 0, decay = 0;
};
TableRow table_row(const quartic::test::ReferenceTable& tab, const WickPairsRow& row) {
    TableRow out;
    for (std::size_t r = 0; r < tab.size(); ++r)
        if (tab.text(r, "regime") == row.regime && tab.number(r, "epsilon") == row.epsilon) {
            out.tau_star = tab.text(r, "tau_star") == "inf" ? INFINITY : tab.number(r, "tau_star");
            out.decay = tab.text(r, "decay") == "inf" ? INFINITY : tab.number(r, "decay");
        }
    return out;
}

const plot::Line& first_line(const plot::Axes& ax) {
    const auto lines = artists_of<plot::Line>(ax);
    REQUIRE_FALSE(lines.empty());
    return *lines.front();
}

}  // namespace

TEST_CASE("wick_pairs: one row per regime and the summary panel", "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    REQUIRE(spec.rows.size() == 6);
    REQUIRE(b.figure.rows == 7);
    REQUIRE(b.figure.cols == 3);
    for (int i = 0; i < 6; ++i) {
        INFO(i);
        CHECK(b.figure.panel(i, 0).title.find("real time") != std::string::npos);
        CHECK(b.figure.panel(i, 1).title.find("imaginary time") != std::string::npos);
        CHECK(b.figure.panel(i, 2).y.scale == plot::Scale::log);
    }
    CHECK(b.figure.panel(6, 0).visible);  // the summary
    CHECK(b.figure.panel(6, 1).visible);  // the square where its points crowd
    CHECK(b.figure.panel(6, 2).visible);  // the summary's key
    CHECK_FALSE(b.figure.panel(6, 2).decorations);
    // Bounce or transit, named with the image archetype and energy.
    const auto label = [&](int row) { return first_line(b.figure.panel(row, 1)).label; };
    CHECK(label(0).find("bounce nc on (−1, −1), <i>ε</i> = −0.5") == 0);
    CHECK(label(1).find("bounce nc on (−1, 0)") == 0);
    CHECK(label(2).find("bounce nc on (−1, +1), <i>ε</i> = −0.3") == 0);
    CHECK(label(3).find("bounce dc on (−1, +1), <i>ε</i> = 0.2") == 0);
    CHECK(label(4).find("transit sc on (−1, −1), <i>ε</i> = 0.2") == 0);
    CHECK(label(5).find("bounce cosh on (0, −1)") == 0);
    CHECK(artists_of<plot::Line>(b.figure.panel(5, 1))[1]->label.find("transit sinh on (0, −1)") ==
          0);
}

TEST_CASE("wick_pairs: compute gives the curves, τ*, the RK4 escape and the decay per row",
          "[report][wick_pairs]") {
    const auto e = report::test::paper_experiment("wick-pairs");
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    const WickPairsResult r = compute(e, spec);
    const quartic::test::ReferenceTable tab("wick/wick_images.csv");
    REQUIRE(r.rows.size() == spec.rows.size());
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
        const WickPairsRowResult& row = r.rows[i];
        INFO(spec.rows[i].regime);
        const core::WickImage& w = row.images.front().w;
        const TableRow want = table_row(tab, spec.rows[i]);
        REQUIRE(want.tau_star > 0);
        // The real-time curve against its own Fourier series.
        REQUIRE(row.real_t.size() == std::size_t(spec.samples));
        REQUIRE(row.real.size() == (std::isinf(want.tau_star) ? 2u : 1u));
        const double amplitude = w.q0 + w.v0 / w.real.Omega0;
        for (std::size_t j = 0; j < row.real_t.size(); ++j)
            CHECK(std::abs(row.real.front().q[j] - series_real(w.real, row.real_t[j])) <
                  1e-12 * amplitude);
        // The image curves against the series continued to imaginary time, inside τ*.
        REQUIRE(row.images.size() == (std::isinf(want.tau_star) ? 2u : 1u));
        const WickImageCheck& c = row.images.front();
        const double limit = std::isfinite(w.tau_star) ? 0.6 * w.tau_star : 3.0;
        int compared = 0;
        for (std::size_t j = 0; j < c.t.size(); ++j)
            if (std::abs(c.t[j]) <= limit) {
                const double s = series_image(w.real, c.t[j]);
                CHECK(std::abs(c.q[j] - s) <= 1e-12 * std::max(std::abs(s), w.q0 + w.v0));
                ++compared;
            }
        CHECK(compared > 100);
        for (const WickImageCheck& k : row.images) {
            CHECK(k.max_relative_error <= e.figure.tolerance);
            CHECK(k.dots_t.size() >= 10);
            for (double q : k.dots_q) CHECK(std::abs(q) <= row.y_top);
        }
        if (std::isinf(want.tau_star)) {
            CHECK(std::isinf(w.tau_star));
            CHECK(row.envelope.empty());
            CHECK(row.frequency.size() == 1);  // one line at Ω0
            continue;
        }
        CHECK(w.tau_star == Approx(want.tau_star).epsilon(1e-15));
        CHECK(c.rk4.escape_time == Approx(want.tau_star).epsilon(1e-4));
        CHECK(row.decay.rate == Approx(want.decay).epsilon(1e-6));
        REQUIRE(row.envelope.size() == row.envelope_f.size());
        CHECK(row.envelope_f.back() == row.w_max);
    }
    // The sweep: every regime with a finite τ*, Ω_L τ* (RK4) on κ (spectrum).
    REQUIRE(r.sweep.size() == 5);
    double worst = 0;
    for (const WickSweep& s : r.sweep) {
        INFO(s.regime->name);
        CHECK(s.regime->archetype.sigma != 0);
        REQUIRE(s.points.size() == std::size_t(spec.sweep));
        for (const WickSweepPoint& p : s.points) {
            CHECK(p.kappa_spectrum == Approx(p.kappa).epsilon(1e-6));
            worst =
                std::max(worst, std::abs(p.omega_tau_rk4 - p.kappa_spectrum) / p.kappa_spectrum);
        }
    }
    CHECK(r.worst == worst);
    CHECK(worst < 1e-6);
}

TEST_CASE("wick_pairs: the images are the real-time series continued to imaginary time",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    double worst = 0;
    for (std::size_t i = 0; i < spec.rows.size(); ++i) {
        const WickRegime& r = wick_regime(spec.rows[i].regime);
        const core::WickImage w =
            core::wick_image(core::backbone_quartic(r.archetype), spec.rows[i].epsilon);
        const plot::Line& l = first_line(b.figure.panel(int(i), 1));
        const double limit = std::isfinite(w.tau_star) ? 0.6 * w.tau_star : 3.0;
        int compared = 0;
        for (std::size_t j = 0; j < l.x.size(); ++j) {
            if (!(std::abs(l.x[j]) <= limit)) continue;
            const double want = series_image(w.real, l.x[j]);
            const double rel = std::abs(l.y[j] - want) / std::max(std::abs(want), w.q0 + w.v0);
            worst = std::max(worst, rel);
            ++compared;
        }
        INFO(spec.rows[i].regime);
        CHECK(compared > 100);
    }
    INFO("worst " << worst);
    CHECK(worst < 1e-12);  // measured: 1.4e-15
}

TEST_CASE("wick_pairs: RK4 dots on the images up to the asymptotes at ±τ*",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    for (std::size_t i = 0; i < spec.rows.size(); ++i) {
        const WickRegime& r = wick_regime(spec.rows[i].regime);
        INFO(r.name);
        const core::WickImage w =
            core::wick_image(core::backbone_quartic(r.archetype), spec.rows[i].epsilon);
        const plot::Axes& ax = b.figure.panel(int(i), 1);
        const auto dots = artists_of<plot::Markers>(ax);
        REQUIRE_FALSE(dots.empty());
        const plot::Markers& m = *dots.front();
        REQUIRE(m.x.size() >= 10);
        double farthest = 0;
        for (std::size_t j = 0; j < m.x.size(); ++j) {
            CHECK(m.y[j] == Approx(w.value(m.x[j])).epsilon(1e-9));
            CHECK(m.y[j] <= *ax.y.max);
            CHECK(m.y[j] >= *ax.y.min);
            farthest = std::max(farthest, m.x[j]);
        }
        // Every text lies inside the box.
        for (const auto* t : artists_of<plot::Text>(ax)) {
            INFO(t->markup);
            if (t->coords == plot::Coords::axes) {
                CHECK(t->x > 0);
                CHECK(t->x < 1);
            } else {
                CHECK(t->x > *ax.x.min);
                CHECK(t->x < *ax.x.max);
                CHECK(t->y > *ax.y.min);
                CHECK(t->y < *ax.y.max);
            }
        }
        if (!std::isfinite(w.tau_star)) {
            CHECK(ax.ref_lines.size() == 2);  // the axes through 0, no asymptote
            CHECK(ax.title.find("<i>τ</i>* = ∞") != std::string::npos);
            continue;
        }
        CHECK(farthest > 0.95 * w.tau_star);  // the dots go up near the pole
        int asymptotes = 0;
        for (const plot::RefLine& rl : ax.ref_lines)
            if (rl.orientation == plot::Orientation::vertical && !rl.dash.empty()) {
                CHECK(std::abs(rl.value) == w.tau_star);
                ++asymptotes;
            }
        CHECK(asymptotes == 2);
        // Named in the legend, by an entry drawn as they are (the box has no room for a
        // note clear of the legend and the curve).
        int named = 0;
        for (const auto* l : artists_of<plot::Line>(ax))
            if (l->label.find("±<i>τ</i>* = <i>κ</i>/") == 0) {
                CHECK_FALSE(l->dash.empty());
                CHECK(std::isnan(l->x.front()));  // no data of its own
                ++named;
            }
        CHECK(named == 1);
        CHECK(artists_of<plot::Text>(ax).empty());
        CHECK(*ax.x.max > w.tau_star);
    }
}

TEST_CASE("wick_pairs: the spectra fall along (4Ω0/ζ) e^{-ωτ*}", "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    for (std::size_t i = 0; i < spec.rows.size(); ++i) {
        const WickRegime& r = wick_regime(spec.rows[i].regime);
        INFO(r.name);
        const core::WickImage w =
            core::wick_image(core::backbone_quartic(r.archetype), spec.rows[i].epsilon);
        const plot::Axes& ax = b.figure.panel(int(i), 2);
        if (!std::isfinite(w.tau_star)) continue;  // one line: the next test
        const auto bars = artists_of<plot::Bars>(ax);
        REQUIRE(bars.size() == 1);
        REQUIRE(bars[0]->x.size() >= 5);
        const double A = 4 * w.real.Omega0 / w.real.zeta;
        int asymptotic = 0;
        for (std::size_t j = 0; j < bars[0]->x.size(); ++j) {
            const double omega = bars[0]->x[j];
            if (omega == 0) continue;  // the DC bar
            const double line = A * std::exp(-omega * w.tau_star);
            // cosh(x) = e^x (1 + e^{-2x})/2: the bars meet the line as e^{-2ωτ*} → 0.
            const double second = std::exp(-2 * omega * w.tau_star);
            if (second < 1e-8) {
                CHECK(bars[0]->height[j] / line == Approx(1).epsilon(2e-8));
                ++asymptotic;
            }
        }
        CHECK(asymptotic >= 2);
    }
}

TEST_CASE("wick_pairs: the harmonic spectrum is one line at ω = Ω0 = √2, n = 1",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    REQUIRE(spec.rows[5].regime == "harmonic");
    // (0, +1): q = √ε cos(√2 t) (eq:simple_harmonic_sols), Ω0 = √2 at every energy.
    const double omega0 = std::sqrt(2.0);
    const plot::Axes& ax = b.figure.panel(5, 2);
    CHECK(artists_of<plot::Bars>(ax).empty());  // no bar spanning a tick interval
    const auto stems = report::test::artists_with_role<plot::Line>(ax, "spectral line");
    REQUIRE(stems.size() == 1);
    REQUIRE(stems[0]->x.size() == 2);
    for (double x : stems[0]->x) CHECK(x == Approx(omega0).epsilon(1e-14));
    CHECK(stems[0]->y[0] == Approx(*ax.y.min));           // from the floor
    CHECK(stems[0]->y[1] == Approx(1.0).epsilon(1e-14));  // |c1| = √ε = 1
    // The axis is ticked at multiples of Ω0, the line's tick named Ω0.
    REQUIRE(ax.x.ticks.size() >= 2);
    CHECK(ax.x.ticks[1] == Approx(omega0).epsilon(1e-14));
    CHECK(plot::plain_text(ax.x.tick_labels[1]) == "Ω0");
}

TEST_CASE("wick_pairs: the summary's key names the regimes in the paper's words",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    std::vector<std::string> labels;
    for (const auto& entry : plot::legend_entries(b.figure.panel(6, 2)))
        labels.push_back(plot::plain_text(entry.label));
    const std::vector<std::string> expected{"(+1, +1) single well",
                                            "(+1, 0) pure quartic",
                                            "(+1, −1) double well, over the barrier",
                                            "(+1, −1) double well, inside one well",
                                            "(−1, +1) middle pocket, between the barriers",
                                            "diagonal"};
    CHECK(labels == expected);
}

TEST_CASE("wick_pairs: the crowded points near κ = π/2 and K'(1/√2) are spread in a zoom",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const plot::Axes &all = b.figure.panel(6, 0), &zoom = b.figure.panel(6, 1);
    // K'(1/√2) = Γ(1/4)²/(4√π) (DLMF 19.20.2 with 23.17: the lemniscatic case).
    const double pure = std::pow(std::tgamma(0.25), 2) / (4 * std::sqrt(std::numbers::pi));
    REQUIRE(zoom.x.min);
    REQUIRE(zoom.x.max);
    CHECK(*zoom.x.min < std::numbers::pi / 2);
    CHECK(*zoom.x.max > pure);
    // Magnified ten times or more against the whole summary.
    CHECK((*all.x.max - *all.x.min) / (*zoom.x.max - *zoom.x.min) > 10);
    // The same points, every set of the summary, in the same order.
    const auto a = artists_of<plot::Markers>(all), z = artists_of<plot::Markers>(zoom);
    REQUIRE(a.size() == z.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i]->x == z[i]->x);
    // Both crowding places are named.
    std::string notes;
    for (const auto* t : artists_of<plot::Text>(zoom)) notes += plot::plain_text(t->markup) + "|";
    CHECK(notes.find("separatrices") != std::string::npos);
    CHECK(notes.find("pure quartic") != std::string::npos);
}

TEST_CASE("wick_pairs: the layout check finds no fault (notes and legends clear of the data)",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    std::vector<std::string> faults;
    for (const plot::LayoutWarning& w :
         plot::check_layout(b.figure, plot::compute_layout(b.figure)))
        faults.push_back(w.message());
    CHECK(faults.empty());
}

TEST_CASE("wick_pairs: the summary points lie on the diagonal", "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    const plot::Axes& ax = b.figure.panel(6, 0);
    const auto sets = artists_of<plot::Markers>(ax);
    REQUIRE(sets.size() == 5);  // every regime with a finite τ*
    double worst = 0, lo = 1e300, hi = 0;
    for (const auto* m : sets) {
        REQUIRE(m->x.size() == std::size_t(spec.sweep));
        for (std::size_t j = 0; j < m->x.size(); ++j) {
            worst = std::max(worst, std::abs(m->y[j] - m->x[j]) / m->x[j]);
            lo = std::min(lo, m->x[j]);
            hi = std::max(hi, m->x[j]);
        }
    }
    INFO("worst " << worst);
    CHECK(worst < 1e-6);  // measured: 2.9e-8 (|Q| = 1e8 is 1/(ζ 1e8) short of the pole)
    CHECK(lo < 1);        // κ ≈ ln(4k)/k → 0 toward the bottom of a (+1,-1) well
    CHECK(hi > 4);        // κ ≈ ln(4/k) toward the (+1,+1) and (-1,+1) equilibria
    const auto& sweep = array(b.data, "sweep");
    CHECK(sweep.size() == 5 * std::size_t(spec.sweep));
}

TEST_CASE("wick_pairs: the JSON lists τ*, the RK4 escape and the decay rate per row",
          "[report][wick_pairs]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const auto& spec = std::get<WickPairsSpec>(e.spec);
    const quartic::test::ReferenceTable tab("wick/wick_images.csv");
    const auto& rows = array(b.data, "rows");
    REQUIRE(rows.size() == spec.rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        INFO(spec.rows[i].regime);
        // The table's τ* and Ω0 τ* at this energy.
        const auto [ts, decay] = table_row(tab, spec.rows[i]);
        REQUIRE(ts > 0);
        if (std::isinf(ts)) {
            // Written as null (non-finite: τ* = ∞, no rate from a single line).
            CHECK(std::isinf(number(rows[i], "tau_star")));
            CHECK(std::isnan(number(rows[i], "decay_rate")));
            CHECK(dump(rows[i]).find("\"tau_star\": null") != std::string::npos);
            continue;
        }
        CHECK(number(rows[i], "tau_star") == Approx(ts).epsilon(1e-15));
        CHECK(number(rows[i], "tau_star_rk4") == Approx(ts).epsilon(1e-4));
        CHECK(number(rows[i], "decay_rate") == Approx(decay).epsilon(1e-6));
    }
    for (const Metric& m : b.metrics) {
        INFO(m.name << ": " << m.value << " (tolerance " << m.tolerance << ")");
        CHECK(m.passed());
    }
    // Per row: RK4 and escape per image, the decay rate where τ* is finite; the summary.
    CHECK(b.metrics.size() == 5 * 3 + 4 + 1);
}

TEST_CASE("wick_pairs: the PNG has the experiment's size and every panel its ink",
          "[report][wick_pairs][raster]") {
    const auto [e, b] = build(report::test::paper_experiment("wick-pairs"));
    const plot::Raster r = report::test::rasterize_checked(e, b.figure);
    const plot::Style& st = b.figure.style;
    const plot::FigureLayout layout = plot::compute_layout(b.figure);
    for (int i = 0; i < 6; ++i) {
        INFO(i);
        // The image in its branch colour, the spectrum's bars.
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, std::size_t(3 * i + 1)),
                                         i == 4 ? st.cycle[1] : st.cycle[0]) > 100);
        // (the harmonic row's one line is drawn opaque)
        CHECK(report::test::count_colour(r, plot::pixel_box(layout, std::size_t(3 * i + 2)),
                                         i == 4 ? st.cycle[1] : st.cycle[0],
                                         i == 5 ? 1 : 0.6) > 50);
    }
}
