// SPDX-License-Identifier: BSD-3-Clause
// Structural resonance of sec:spacecraft, "Parity selection gives engineering leverage"
// A: the steady-state RMS of a mode against its frequency ω_s for loads read from the
// body's rates (core/resonance.hpp), the exact curve from the loads' Fourier series and
// RK4 dots from Euler's equations with the mode integrated from rest. Marks at every
// n Ω0, solid where the load's series holds the harmonic n and faint where it has none:
// the rate of an axis keeps its parity channel (eq:proof_space_class), and so does its
// derivative; a centrifugal product ω_a ω_b mixes them (docs/design.md §2, "Structural
// resonance"). An inset at the strongest resonance shows η(t) over one period, exact
// against RK4.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/grid.hpp"
#include "plot/markup.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/resonance/spec.hpp"
#include "report/parallel.hpp"

namespace quartic::report {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double two_pi = 2 * std::numbers::pi;

double Omega0_of(const core::FourierCoefficients& g) { return two_pi / g.period; }

bool holds(const core::FourierCoefficients& g, int n) {
    return n <= g.n_max() && (g.cos_part[std::size_t(n)] != 0 || g.sin_part[std::size_t(n)] != 0);
}

// The sweep: `samples` points over the range, and 13 about each n Ω0 (n Ω0 (1 + ζu),
// u = 0, ±¼, ±½, ±1, ±2, ±4, ±8) that resolve the peaks of width ζ n Ω0.
std::vector<double> sweep_grid(const ResonanceSpec& spec, const ResonanceDrive& d, double Omega0) {
    std::vector<double> extra;
    const Interval r = spec.range;
    for (int n = 1; n <= int(std::floor(r.hi)); ++n)
        for (double u : {0.0, 0.25, -0.25, 0.5, -0.5, 1.0, -1.0, 2.0, -2.0, 4.0, -4.0, 8.0, -8.0}) {
            const double x = n * (1 + d.zeta * u);
            if (x >= r.lo && x <= r.hi) extra.push_back(x);
        }
    std::vector<double> grid = detail::merged(core::linear_grid(r.lo, r.hi, spec.samples), extra);
    for (double& x : grid) x *= Omega0;
    return grid;
}

// The largest RMS at a forbidden n Ω0 over the smallest at an allowed one.
double forbidden_ratio(const std::vector<ResonancePeak>& peaks) {
    double forbidden = -1, allowed = std::numeric_limits<double>::infinity();
    for (const ResonancePeak& p : peaks) {
        if (p.allowed)
            allowed = std::min(allowed, p.rms);
        else
            forbidden = std::max(forbidden, p.rms);
    }
    return forbidden >= 0 && std::isfinite(allowed) ? forbidden / allowed : nan;
}

// One RK4 reference of a drive.
struct Job {
    std::size_t drive = 0;
    double omega_s = 0;
    bool inset = false;
};

std::vector<Job> jobs_of(const ResonanceSpec& spec, const std::vector<DriveResult>& drives) {
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < drives.size(); ++i) {
        const ReferenceFrequencies f =
            reference_frequencies(spec, spec.drives[i], drives[i].series);
        if (f.strongest > 0) jobs.push_back({i, f.strongest, true});
        for (double ws : f.listed)
            if (ws != f.strongest) jobs.push_back({i, ws, false});
    }
    return jobs;
}

void run_job(const ResonanceSpec& spec, const core::BodySpectrum& body, double tolerance,
             const Job& job, DriveResult& out, ResonanceCheck& check) {
    const ResonanceDrive& d = spec.drives[job.drive];
    const core::Mode mode{job.omega_s, d.zeta};
    const core::SteadyState eta = core::steady_state(out.series, mode);
    const core::ReferencePlan plan =
        core::reference_plan(spec.body.inertia, spec.body.omega0, body.epoch, eta, mode, tolerance);
    const core::ResonanceRK4 r =
        core::rk4_resonance(spec.body.inertia, spec.body.omega0, d.load, mode, plan);
    check = {job.omega_s, eta.rms(), r.rms, r.energy_drift};
    if (!job.inset) return;
    out.inset_omega_s = job.omega_s;
    const double t0 = r.t.front();
    const std::size_t stride = std::max<std::size_t>(1, r.t.size() / 400);
    for (std::size_t j = 0; j < r.t.size(); j += stride) {
        out.inset_t.push_back((r.t[j] - t0) / body.period);
        out.inset_rk4.push_back(r.eta[j]);
        out.inset_exact.push_back(eta.value(r.t[j] - body.epoch));
    }
}

// The RK4 references of every drive, on the threads this figure's share of the run
// leaves (parallel.hpp; each job alone decides its numbers, so the result does not
// depend on the threads).
void run_references(const ResonanceSpec& spec, const core::BodySpectrum& body, double tolerance,
                    std::vector<DriveResult>& drives) {
    const std::vector<Job> jobs = jobs_of(spec, drives);
    std::vector<ResonanceCheck> checks(jobs.size());
    parallel_for(jobs.size(), available_threads(), [&](std::size_t i) {
        run_job(spec, body, tolerance, jobs[i], drives[jobs[i].drive], checks[i]);
    });
    for (std::size_t i = 0; i < jobs.size(); ++i) drives[jobs[i].drive].rk4.push_back(checks[i]);
    for (DriveResult& d : drives)
        std::sort(d.rk4.begin(), d.rk4.end(), [](const ResonanceCheck& a, const ResonanceCheck& b) {
            return a.omega_s < b.omega_s;
        });
}

}  // namespace

std::vector<ResonancePeak> peaks_of(const ResonanceSpec& spec, const ResonanceDrive& d,
                                    const core::FourierCoefficients& g) {
    std::vector<ResonancePeak> peaks;
    const double Omega0 = Omega0_of(g);
    for (int n = 1; n <= int(std::floor(spec.range.hi)); ++n) {
        if (n < spec.range.lo) continue;
        const double w = n * Omega0;
        peaks.push_back({n, w, core::steady_rms(g, {w, d.zeta}), holds(g, n)});
    }
    return peaks;
}

ReferenceFrequencies reference_frequencies(const ResonanceSpec& spec, const ResonanceDrive& d,
                                           const core::FourierCoefficients& g) {
    ReferenceFrequencies f;
    double top = 0;
    for (const ResonancePeak& p : peaks_of(spec, d, g))
        if (p.allowed && p.rms > top) {
            top = p.rms;
            f.strongest = p.frequency;
        }
    for (double x : spec.rk4) f.listed.push_back(x * Omega0_of(g));
    return f;
}

ResonanceResult compute(const Experiment& e, const ResonanceSpec& spec) {
    ResonanceResult r;
    const core::BodySpectrum spectrum =
        core::body_series(spec.body.inertia, spec.body.omega0, spec.series_tolerance);
    r.Omega0 = two_pi / spectrum.period;
    const core::TorqueFreeBody body(spec.body.inertia, spec.body.omega0);
    for (const core::BodyAxis& a : body.axes()) {
        r.channels[std::size_t(a.axis - 1)] = core::channel_of(body, a);
        r.principal[std::size_t(a.axis - 1)] = a.principal;
    }
    for (const ResonanceDrive& d : spec.drives) {
        DriveResult out;
        out.series = core::drive_series(spectrum, d.load, spec.series_tolerance);
        out.omega_s = sweep_grid(spec, d, r.Omega0);
        for (double w : out.omega_s) out.rms.push_back(core::steady_rms(out.series, {w, d.zeta}));
        out.peaks = peaks_of(spec, d, out.series);
        out.forbidden_ratio = forbidden_ratio(out.peaks);
        r.drives.push_back(std::move(out));
    }
    // The common `tolerance`, the one the JSON and the metrics report.
    run_references(spec, spectrum, e.figure.tolerance, r.drives);
    return r;
}

// ---------------------------------------------------------------- JSON

namespace {

Json drive_json(const ResonanceSpec& spec, const ResonanceDrive& d, const DriveResult& r,
                double Omega0) {
    Json axes = Json::array();
    for (int i = 0; i < core::axis_count(d.load.drive); ++i)
        axes.push_back(d.load.axes[std::size_t(i)]);
    Json peaks = Json::array();
    for (const ResonancePeak& p : r.peaks)
        peaks.push_back(Json::object(
            {{"n", p.n}, {"frequency", p.frequency}, {"rms", p.rms}, {"allowed", p.allowed}}));
    Json rk4 = Json::array();
    for (const ResonanceCheck& c : r.rk4)
        rk4.push_back(Json::object(
            {{"omega_s", c.omega_s}, {"rms_exact", c.rms_exact}, {"rms_rk4", c.rms_rk4}}));
    return Json::object({{"drive", core::to_string(d.load.drive)},
                         {"axes", std::move(axes)},
                         {"zeta", d.zeta},
                         {"body", Json::object({{"inertia", detail::vec_json(spec.body.inertia)},
                                                {"omega", detail::vec_json(spec.body.omega0)}})},
                         {"Omega0", Omega0},
                         {"sweep", Json::object({{"omega_s", detail::numbers_json(r.omega_s)},
                                                 {"rms", detail::numbers_json(r.rms)}})},
                         {"peaks", std::move(peaks)},
                         {"forbidden_ratio", r.forbidden_ratio},
                         {"rk4", std::move(rk4)}});
}

// "rate ω₁", "centrifugal ω₃ω₃" (plain) for metric names.
std::string load_text(const core::Load& l) {
    static const char* sub[] = {"₁", "₂", "₃"};
    const std::string a = std::string("ω") + sub[l.axes[0] - 1];
    const std::string b = std::string("ω") + sub[l.axes[1] - 1];
    switch (l.drive) {
    case core::Drive::rate: return "rate " + a;
    case core::Drive::acceleration: return "acceleration d" + a + "/dt";
    case core::Drive::centrifugal: break;
    }
    return "centrifugal " + a + b;
}

}  // namespace

Json figure_data(const Experiment& e, const ResonanceSpec& spec, const ResonanceResult& r) {
    Json drives = Json::array();
    for (std::size_t i = 0; i < r.drives.size(); ++i)
        drives.push_back(drive_json(spec, spec.drives[i], r.drives[i], r.Omega0));
    return Json::object({{"tolerance", e.figure.tolerance}, {"drives", std::move(drives)}});
}

std::vector<Metric> figure_metrics(const Experiment& e, const ResonanceSpec& spec,
                                   const ResonanceResult& r) {
    std::vector<Metric> out;
    for (std::size_t i = 0; i < r.drives.size(); ++i) {
        double worst = 0, drift = 0;
        for (const ResonanceCheck& c : r.drives[i].rk4) {
            worst = std::max(worst, std::abs(c.rms_rk4 - c.rms_exact) / c.rms_exact);
            drift = std::max(drift, c.energy_drift);
        }
        out.push_back({fmt::format("resonance, {}: |RMS RK4 − exact| / exact",
                                   load_text(spec.drives[i].load)),
                       worst, e.figure.tolerance, drift});
    }
    return out;
}

}  // namespace quartic::report

// ---------------------------------------------------------------- drawing

namespace quartic::report {
namespace {

const char* const role_name[] = {"major", "intermediate", "minor"};

// "ω₁" in markup at the title's size.
std::string omega_markup(int axis, const plot::Style& style) {
    return detail::indexed("ω", axis, true, style.font.title);
}

// What the harmonics of a series are: "even cosine + DC", "odd sine", "even sine", ...
std::string series_channel(const core::FourierCoefficients& g) {
    bool odd = false, even = false, cosine = false, sine = false;
    for (int n = 1; n <= g.n_max(); ++n) {
        const bool c = g.cos_part[std::size_t(n)] != 0, s = g.sin_part[std::size_t(n)] != 0;
        if (!c && !s) continue;
        (n % 2 ? odd : even) = true;
        cosine |= c;
        sine |= s;
    }
    std::string text = odd && even ? "all" : odd ? "odd" : even ? "even" : "no";
    text += cosine && sine ? " harmonics" : cosine ? " cosine" : sine ? " sine" : " harmonics";
    return g.dc != 0 ? text + " + DC" : text;
}

std::string panel_title(const ResonanceDrive& d, const ResonanceResult& r, const DriveResult& dr,
                        const plot::Style& style) {
    const int a = d.load.axes[0], b = d.load.axes[1];
    const std::string axis = fmt::format("axis {} ({})", a, role_name[r.principal[a - 1] - 1]);
    const std::string chan(core::to_string(r.channels[std::size_t(a - 1)]));
    switch (d.load.drive) {
    case core::Drive::rate:
        return fmt::format("rate {}: {}, {}", omega_markup(a, style), axis, chan);
    case core::Drive::acceleration:
        return fmt::format("acceleration d{}/d<i>t</i>: {}, {}", omega_markup(a, style), axis,
                           chan);
    case core::Drive::centrifugal: break;
    }
    const std::string product =
        a == b ? omega_markup(a, style) + "²" : omega_markup(a, style) + omega_markup(b, style);
    return fmt::format("centrifugal {}: {} × {} → {}", product,
                       core::to_string(r.channels[std::size_t(a - 1)]),
                       core::to_string(r.channels[std::size_t(b - 1)]), series_channel(dr.series));
}

struct Cell {
    int row = 0, col = 0;
};

// Rate and acceleration in a row each, the column their axis; centrifugal drives three
// to a row below them.
std::vector<Cell> cells_of(const ResonanceSpec& spec, int& rows) {
    auto any = [&](core::Drive k) {
        return std::any_of(spec.drives.begin(), spec.drives.end(),
                           [&](const ResonanceDrive& d) { return d.load.drive == k; });
    };
    const int rate_row = 0, acc_row = any(core::Drive::rate) ? 1 : 0;
    const int cf_row = acc_row + (any(core::Drive::acceleration) ? 1 : 0);
    std::vector<Cell> cells;
    int centrifugal = 0;
    for (const ResonanceDrive& d : spec.drives) {
        if (d.load.drive == core::Drive::centrifugal) {
            cells.push_back({cf_row + centrifugal / 3, centrifugal % 3});
            ++centrifugal;
        } else {
            cells.push_back(
                {d.load.drive == core::Drive::rate ? rate_row : acc_row, d.load.axes[0] - 1});
        }
    }
    rows = cf_row + (centrifugal + 2) / 3;
    return cells;
}

struct Looks {
    plot::Color exact, rk4, mark;
};

void draw_marks(plot::Axes& ax, const DriveResult& d, double lo, double hi, const Looks& k,
                const plot::Style& style) {
    const double label_y = lo * std::pow(hi / lo, 0.03);
    for (const ResonancePeak& p : d.peaks) {
        auto& l = ax.line({double(p.n), double(p.n)}, {lo, hi});
        l.role = p.allowed ? "allowed harmonic" : "absent harmonic";
        l.color = k.mark;
        l.alpha = p.allowed ? 0.55 : 0.3;
        l.width = p.allowed ? 0.8 : 0.7;
        l.dash = p.allowed ? plot::dash::solid() : plot::dash::dotted();
        auto& t = ax.text(double(p.n), label_y, fmt::format(" {}", p.n));
        t.valign = plot::VAlign::bottom;
        t.size = 0.85 * style.font.annotation;
        t.color = p.allowed ? style.text : plot::Color{0.6, 0.6, 0.6};
    }
}

void draw_inset(plot::Axes& ax, const DriveResult& d, double Omega0, const Looks& k,
                const plot::Style& style) {
    if (d.inset_t.empty()) return;
    plot::Inset in;
    in.bounds = {0.47, 0.55, 0.52, 0.44};
    plot::Axes& a = in.axes;
    double top = 0;
    for (double v : d.inset_exact) top = std::max(top, std::abs(v));
    a.y.min = -1.15 * top;
    a.y.max = 1.9 * top;  // room for the label above the curve
    a.line(d.inset_t, d.inset_exact).color = k.exact;
    auto& m = a.markers(d.inset_t, d.inset_rk4);
    m.color = k.rk4;
    m.every = std::max<int>(1, int(d.inset_t.size()) / 24);
    m.size = 0.6 * style.lines.marker_size;
    a.x.min = 0;
    a.x.max = 1;
    a.x.margin = 0;
    const double n = std::round(d.inset_omega_s / Omega0 * 1e6) / 1e6;
    auto& t = a.text(0.03, 0.95,
                     "<i>η</i>(<i>t</i>/<i>T</i>), <i>ω</i>" +
                         plot::sub("s", 0.8 * style.font.annotation) + " = " +
                         (n == 1 ? std::string() : detail::number_text(n)) + "<i>Ω</i>₀",
                     plot::Coords::axes);
    t.valign = plot::VAlign::top;
    t.size = 0.8 * style.font.annotation;
    ax.insets.push_back(std::move(in));
}

void draw_drive(plot::Axes& ax, const DriveResult& d, double Omega0, const Looks& k,
                const plot::Style& style) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (double v : d.rms)
        if (v > 0) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    // Room below for the labels n and above for the inset.
    const double span = hi / lo;
    lo /= std::pow(span, 0.3);  // the labels n stand below the lowest response
    hi *= std::pow(span, 0.75);
    std::vector<double> x;
    for (double w : d.omega_s) x.push_back(w / Omega0);
    draw_marks(ax, d, lo, hi, k, style);
    auto& exact = ax.line(x, d.rms, "exact steady state");
    exact.color = k.exact;
    exact.role = "exact RMS";
    std::vector<double> rx, ry;
    for (const ResonanceCheck& c : d.rk4) {
        rx.push_back(c.omega_s / Omega0);
        ry.push_back(c.rms_rk4);
    }
    auto& dots = ax.markers(rx, ry, "RK4 from rest (last period)");
    dots.color = k.rk4;
    dots.role = "RK4 RMS";
    ax.y.scale = plot::Scale::log;
    ax.y.min = lo;
    ax.y.max = hi;
    ax.legend.show = false;
    draw_inset(ax, d, Omega0, k, style);
}

// A legend of its own in an otherwise empty cell (or over the first panel).
void legend_panel(plot::Axes& ax, const Looks& k, bool own_cell) {
    auto sample = [&](const std::string& label, plot::Color c, double alpha,
                      std::vector<double> dash) -> plot::Line& {
        auto& l = ax.line({nan}, {nan}, label);
        l.role = "legend sample";
        l.color = c;
        l.alpha = alpha;
        l.dash = std::move(dash);
        return l;
    };
    sample("exact steady state (log RMS)", k.exact, 1, {});
    auto& m = ax.markers({nan}, {nan}, "RK4 of Euler's equations and the mode, from rest");
    m.color = k.rk4;
    m.role = "legend sample";
    sample("<i>n</i><i>Ω</i>₀ held by the drive's series", k.mark, 0.55, {});
    sample("<i>n</i><i>Ω</i>₀ absent from it", k.mark, 0.3, plot::dash::dotted());
    ax.legend.show = true;
    if (!own_cell) return;
    ax.visible = true;
    ax.decorations = false;
    ax.grid = false;
    ax.x.min = 0;
    ax.x.max = 1;
    ax.y.min = 0;
    ax.y.max = 1;
    ax.legend.position = plot::LegendPos::center;
    ax.legend.frame = false;
}

}  // namespace

plot::Figure draw(const Experiment& e, const ResonanceSpec& spec, const ResonanceResult& r,
                  const plot::Style& style) {
    int rows = 1;
    const std::vector<Cell> cells = cells_of(spec, rows);
    plot::Figure fig = detail::make_figure(e, style, rows, 3, 0);
    const Looks k{style.cycle[0], style.cycle[3], style.text};
    std::vector<bool> used(std::size_t(rows) * 3, false);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        plot::Axes& ax = fig.panel(cells[i].row, cells[i].col);
        used[std::size_t(cells[i].row) * 3 + std::size_t(cells[i].col)] = true;
        ax.visible = true;
        ax.title = panel_title(spec.drives[i], r, r.drives[i], style);
        ax.x.label = "<i>ω</i>" + plot::sub("s", style.font.label) + " / <i>Ω</i>₀";
        if (cells[i].col == 0) ax.y.label = "RMS of <i>η</i>";
        draw_drive(ax, r.drives[i], r.Omega0, k, style);
    }
    const auto free = std::find(used.begin(), used.end(), false);
    if (free != used.end()) {
        const int p = int(free - used.begin());
        legend_panel(fig.panel(p / 3, p % 3), k, true);
    } else {
        legend_panel(fig.panel(cells[0].row, cells[0].col), k, false);
    }
    return fig;
}

}  // namespace quartic::report
