// SPDX-License-Identifier: BSD-3-Clause
// kind: spacecraft (the paper's Fig. 2), read and checked against the physics of the
// torque-free body (templates/SCHEMA.md).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/rigid_body.hpp"
#include "core/spacecraft_setup.hpp"
#include "report/kinds/spacecraft/spec.hpp"

namespace quartic::report {

std::string_view to_string(SpacecraftRow row) {
    return row == SpacecraftRow::time ? "time" : "spectrum";
}

namespace detail {

namespace {

// The normalized form {C1, T, moments?}: C3 < C1 from the root finder (eq:Dzhanibekov_period).
bool read_normalized(MapReader& r, SpacecraftColumn& c) {
    const auto C1 = r.required_number("C1", Bounds::above(0));
    const auto T = r.required_number("T", Bounds::above(0));
    const std::optional<core::Vec3> given =
        r.has("moments") ? read_moments(r, "moments", true)
                         : std::optional<core::Vec3>(core::normalized_moments);
    if (!C1 || !T || !given) return false;
    const double shortest = 2 * std::numbers::pi / std::sqrt(*C1);
    if (!(*T > shortest)) {
        r.diagnostics().error(
            r.field("T")->at,
            fmt::format("expected {} to be above 2π/√C1 = {:.6g} (the shortest clock of the "
                        "normalized form, C3 -> 0), got {}",
                        r.subject("T"), shortest, *T));
        return false;
    }
    core::NormalizedBody b;
    try {
        // The plateau start (sqrt(k'²), k, 0) carries the orbit by k'², the small number
        // near the separatrix, so the period is the one asked for to round-off; the
        // paper's start (1, 0, k) would round k and miss T = 32 by 3e-12 relative. Both
        // lie on the same orbit, and the figure is drawn from its canonical phase.
        b = core::normalized_body(*C1, *T, *given, core::StartPhase::plateau);
    } catch (const core::DomainError& e) {
        r.diagnostics().error(r.field("T")->at,
                              fmt::format("expected {} to be a period the normalized form can "
                                          "reach, got {} ({})",
                                          r.subject("T"), *T, e.what()));
        return false;
    }
    c.normalized = true;
    c.C1 = b.C1;
    c.C3 = b.C3;
    c.k = b.k;
    c.inertia = b.inertia;
    c.omega0 = b.omega0;
    return true;
}

// {moments, omega}: any body, any ω(0).
bool read_body(MapReader& r, SpacecraftColumn& c) {
    r.required("moments", "a list of 3 positive numbers [I1, I2, I3]");
    const auto I = read_moments(r, "moments", false);
    r.required("omega", "a list of 3 numbers [w1, w2, w3]");
    const auto w = read_vec3(r, "omega", {"w1", "w2", "w3"}, Bounds::any());
    if (!I || !w) return false;
    if ((*w)[0] == 0 && (*w)[1] == 0 && (*w)[2] == 0) {
        r.diagnostics().error(r.field("omega")->at,
                              fmt::format("expected {} to be a nonzero angular velocity, got "
                                          "[0, 0, 0] (a body at rest)",
                                          r.subject("omega")));
        return false;
    }
    c.inertia = *I;
    c.omega0 = *w;
    return true;
}

// The column must have a finite period: the separatrix has a continuum, not lines.
bool check_periodic(SpacecraftColumn& c, Position at, const std::string& owner, Diagnostics& diag) {
    try {
        const core::TorqueFreeBody body(c.inertia, c.omega0);
        c.T = body.T();
        c.branch = body.branch();
    } catch (const core::DomainError& e) {
        diag.error(at,
                   fmt::format("expected {} to be a torque-free body the core can solve, got {}",
                               owner, e.what()));
        return false;
    }
    if (std::isfinite(c.T) && c.T > 0) return true;
    const bool sphere = c.inertia[0] == c.inertia[1] && c.inertia[1] == c.inertia[2];
    diag.error(at, fmt::format("expected {} to be a periodic motion, got {}", owner,
                               sphere ? "a constant ω (three equal moments)"
                                      : "the Dzhanibekov separatrix C1 = C3 (E = L²/(2 I2)): it "
                                        "has no period and no lines"));
    return false;
}

}  // namespace

bool read_torque_free_body(MapReader& r, SpacecraftColumn& c, Position at,
                           const std::string& owner) {
    const bool normalized = r.has("C1") || r.has("T");
    const bool body = r.has("omega");
    if (normalized == body) {
        r.diagnostics().error(at, fmt::format("expected either C1, T (the paper's normalized "
                                              "form) or moments, omega in {}, got {}",
                                              owner, normalized ? "both" : "neither"));
        return false;
    }
    if (!(normalized ? read_normalized(r, c) : read_body(r, c))) return false;
    return check_periodic(c, at, owner, r.diagnostics());
}

namespace {

std::optional<SpacecraftColumn> read_column(const YamlNode& item, const std::string& owner,
                                            Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "C1", "T", "moments", "omega"}) r.allow(key);
    if (!r.reject_unknown("a spacecraft column")) return std::nullopt;
    SpacecraftColumn c;
    c.label = r.text("label", "");
    c.position = item.position;
    if (!read_torque_free_body(r, c, item.position, owner)) return std::nullopt;
    return c;
}

// rows: a list of 1 or 2 distinct names from {time, spectrum}.
std::vector<SpacecraftRow> read_rows(MapReader& top, std::vector<SpacecraftRow> fallback) {
    return read_choice_list(top, "rows", {"time", "spectrum"},
                            {SpacecraftRow::time, SpacecraftRow::spectrum}, "row", 1, 2)
        .value_or(std::move(fallback));
}

// The spectrum's overlay projects RK4 onto the harmonics in the frequency range: they
// must lie below the Nyquist limit of the Fourier samples.
void check_fourier_samples(MapReader& top, const SpacecraftSpec& spec) {
    if (!spec.numerical_spectrum) return;
    for (std::size_t i = 0; i < spec.columns.size(); ++i) {
        const double Omega0 = 2 * std::numbers::pi / spec.columns[i].T;
        const double n = std::ceil(spec.frequency_range.hi / Omega0);
        if (2 * n < spec.fourier_samples) continue;
        top.diagnostics().error(
            top.has("fourier_samples") ? top.field("fourier_samples")->at : top.position(),
            fmt::format("expected 'fourier_samples' above {} (twice the highest harmonic, n = {}, "
                        "that column {} shows up to frequency {}), got {}",
                        2 * n, n, i + 1, spec.frequency_range.hi, spec.fourier_samples));
        return;
    }
}

}  // namespace

}  // namespace detail

const KeyTable<SpacecraftSpec>& SpacecraftSpec::keys() {
    using S = SpacecraftSpec;
    static const KeyTable<S> table{
        {"columns",
         {},
         Bounds::any(),
         "1 to 6 columns, forms below",
         "list of columns",
         "(required)"},
        {"rows",
         {},
         Bounds::any(),
         "1 or 2 distinct of `time`, `spectrum`",
         "list of names",
         "`[time, spectrum]`"},
        {"envelopes", &S::envelopes, Bounds::any(),
         "the kernels 2Ω0/(ζ cosh(κΩ/Ω_L)), 2Ω0/(ζ sinh(κΩ/Ω_L)) through the lines "
         "(eq:spectral_sep times the spacing ΔΩ = 2Ω0)"},
        {"numerical_spectrum", &S::numerical_spectrum, Bounds::any(),
         "RK4's Fourier coefficients over one period, drawn over the lines"},
        {"frequency_range", &S::frequency_range, Bounds::closed(0, 1e6),
         "the spectrum panels' frequency axis (rad per unit time)"},
        {"weight_range", &S::weight_range, Bounds::above_up_to(0, 1e12),
         "the spectrum panels' logarithmic weight axis"},
        {"periods", &S::periods, Bounds::above_up_to(0, 100), "periods per time panel"},
        {"samples", &S::samples, detail::samples_bounds, "points of the RK4 lines per time panel"},
        {"markers", &S::markers, detail::markers_bounds,
         "spectral-series dots per time panel (the paper's Fig. 2: numerical lines, spectral "
         "dots)"},
        {"fourier_samples", &S::fourier_samples, Bounds::closed(16, 65536),
         "RK4 samples per period for the Fourier projection; must exceed twice the highest "
         "harmonic in `frequency_range` of every column"},
        {"rk4_steps", &S::rk4_steps, Bounds::closed(256, 1e7), "RK4 steps per period"},
        {"relative_tolerance", &S::relative_tolerance, Bounds::above_up_to(0, 1),
         "the largest relative \\|analytic − RK4\\| of every harmonic above 1e-6 of the largest"},
    };
    return table;
}

void read_spec(MapReader& top, SpacecraftSpec& spec) {
    spec.columns = detail::read_items<SpacecraftColumn>(top, "columns", "column", 1, 6,
                                                        "{C1: 1, T: 8}", true, detail::read_column);
    spec.rows = detail::read_rows(top, spec.rows);
    read_keys(top, SpacecraftSpec::keys(), spec);
    detail::check_fourier_samples(top, spec);
}

// Per column: RK4 to the spectrum's epoch (under a period) and over one period for the
// Fourier projection, and over `periods` (from the epoch) for the time row.
Work work(const SpacecraftSpec& spec, const FigureSettings&) {
    const bool time_row =
        std::find(spec.rows.begin(), spec.rows.end(), SpacecraftRow::time) != spec.rows.end();
    const double periods = 2 + (time_row ? 1 + spec.periods : 0);
    Work w;
    w.rk4_steps = {double(spec.columns.size()) * periods * double(spec.rk4_steps),
                   {"rk4_steps", "periods", "columns"}};
    for (const SpacecraftColumn& c : spec.columns) w.text_code_points.value += code_points(c.label);
    w.text_code_points.keys = {"columns"};
    return w;
}

}  // namespace quartic::report
