// SPDX-License-Identifier: BSD-3-Clause
// kind: wick_pairs, read and checked against the physics: every row must be a bound
// periodic motion of its regime (templates/SCHEMA.md).
#include "report/kinds/wick_pairs/spec.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/wick.hpp"
#include "report/kinds/quartic_case.hpp"

namespace quartic::report {

const std::vector<WickRegime>& wick_regimes() {
    const double inf = std::numeric_limits<double>::infinity();
    static const std::vector<WickRegime> regimes{
        {"single_well", {1, 1}, "epsilon > 0", 0, inf, "single well"},
        {"pure_quartic", {1, 0}, "epsilon > 0", 0, inf, "pure quartic"},
        {"double_well_over",
         {1, -1},
         "epsilon > 0 (over the barrier)",
         0,
         inf,
         "double well, over the barrier"},
        {"double_well_inside",
         {1, -1},
         "-1/2 < epsilon < 0 (inside one well)",
         -0.5,
         0,
         "double well, inside one well"},
        {"barrier_well",
         {-1, 1},
         "0 < epsilon < 1/2 (between the barriers)",
         0,
         0.5,
         "middle pocket, between the barriers"},
        {"harmonic", {0, 1}, "epsilon > 0", 0, inf, "simple harmonic"},
    };
    return regimes;
}

const WickRegime& wick_regime(std::string_view name) {
    for (const WickRegime& r : wick_regimes())
        if (r.name == name) return r;
    throw std::logic_error("wick_regime: unknown regime " + std::string(name));
}

namespace {

std::vector<std::string> regime_names() {
    std::vector<std::string> names;
    for (const WickRegime& r : wick_regimes()) names.emplace_back(r.name);
    return names;
}

// Why ε is not a bound periodic motion of the regime, or empty when it is.
std::string refusal(const WickRegime& r, double eps) {
    const core::Quartic u = core::backbone_quartic(r.archetype);
    const std::string a = detail::archetype_name(r.archetype);
    const double minimum = core::potential_minimum(u);
    if (eps < minimum)
        return fmt::format("epsilon = {} below the minimum of V, {} (no motion has it)", eps,
                           minimum);
    const core::Classification c = core::classify(u, eps);
    switch (c.regime) {
    case core::Regime::separatrix:
        return fmt::format(
            "the separatrix of {} at epsilon = {} (no period and no spectrum to read tau* "
            "from: refused; its image, sqrt(2) sec or tan, is not drawn)",
            a, eps);
    case core::Regime::equilibrium:
        return fmt::format("the resting equilibrium of {} at epsilon = {} (nothing moves)", a, eps);
    case core::Regime::unbound: return fmt::format("unbound motion of {} at epsilon = {}", a, eps);
    default: break;
    }
    if (!(eps > r.lo && eps < r.hi)) {
        const bool over = eps > 0;
        return fmt::format("the motion of {} {} at epsilon = {} (use regime '{}')", a,
                           over ? "over the barrier" : "inside one well", eps,
                           over ? "double_well_over" : "double_well_inside");
    }
    try {
        const core::WickImage w = core::wick_image(u, eps);
        // τ* is read off the spectrum from two harmonics above 1e-14 of the largest
        // (core::spectral_decay_rate): toward the harmonic limit (k → 0, or 1/k → 0 at the
        // well bottom) they fall like e^(−2 Ω0 τ*) and the comb keeps one line.
        if (std::isfinite(w.tau_star) && !std::isfinite(core::spectral_decay_rate(w.real).rate))
            return fmt::format(
                "a spectrum of one line at epsilon = {} (the harmonics fall like "
                "e^(-2 Omega0 tau*) = e^({:.4g}), below 1e-14 of the first: too close to the "
                "harmonic limit to read tau* off the spectrum)",
                eps, -2 * w.real.Omega0 * w.tau_star);
    } catch (const core::DomainError& e) {
        return e.what();
    }
    return {};
}

// The image's scale near its pole, 1/(ζ τ*) (Q ≈ 1/(ζ (τ* − τ))), or its amplitude
// sqrt(E/c2) when τ* = ∞ (the harmonic archetype's cosh and sinh).
double image_scale(const core::WickImage& w) {
    if (!std::isfinite(w.tau_star)) return w.q0 > 0 ? w.q0 : w.v0 / w.real.Omega0;
    return 1 / (w.real.zeta * w.tau_star);
}

// The RK4 image escapes at |Q| = escape_level, 1/(ζ escape_level) short of τ*, a
// fraction scale/escape_level of τ*: the escape time measures τ* (to 1e-4 in the figure's
// check) only where the level is far above the image's scale. Refused below 1e5 times
// that scale (a tenth of the check's tolerance): in the single well at the default level
// 1e8, ε above about 1e12, where the image starts at |Q| ≈ 1e3.
void check_escape_level(MapReader& top, const WickPairsSpec& spec) {
    constexpr double margin = 1e5;
    for (std::size_t i = 0; i < spec.rows.size(); ++i) {
        const WickPairsRow& row = spec.rows[i];
        const WickRegime& r = wick_regime(row.regime);
        const core::WickImage w =
            core::wick_image(core::backbone_quartic(r.archetype), row.epsilon);
        const double scale = image_scale(w);
        if (spec.escape_level >= margin * scale) continue;
        top.diagnostics().error(
            row.epsilon_at,
            fmt::format("expected row {} to have an image whose scale ({:.4g}) lies at least "
                        "1e5 times below 'escape_level' ({}), where its RK4 escape measures "
                        "tau*, got epsilon = {}: lower epsilon or raise 'escape_level'",
                        i + 1, scale, spec.escape_level, row.epsilon));
    }
}

std::optional<WickPairsRow> read_row(const YamlNode& item, const std::string& owner,
                                     Diagnostics& diag) {
    MapReader r(item, diag, owner);
    for (const char* key : {"label", "regime", "epsilon"}) r.allow(key);
    if (!r.reject_unknown("a wick_pairs row")) return std::nullopt;
    WickPairsRow row;
    row.label = r.text("label", "");
    row.position = item.position;
    const auto regime = detail::read_choice(r, "regime", regime_names(), true);
    const auto eps = r.required_number("epsilon", Bounds::any());
    if (!regime || !eps) return std::nullopt;
    row.regime = *regime;
    row.epsilon = *eps;
    row.epsilon_at = r.field("epsilon")->at;
    const WickRegime& w = wick_regime(row.regime);
    if (const std::string why = refusal(w, row.epsilon); !why.empty()) {
        diag.error(
            r.field("epsilon")->at,
            fmt::format("expected {} to be a bound periodic motion of regime '{}' ({}, {}), "
                        "got {}",
                        owner, w.name, detail::archetype_name(w.archetype), w.energies, why));
        return std::nullopt;
    }
    return row;
}

}  // namespace

const KeyTable<WickPairsSpec>& WickPairsSpec::keys() {
    static const KeyTable<WickPairsSpec> table{
        {"rows", {}, Bounds::any(), "1 to 8 rows, forms below", "list of rows", "(required)"},
        {"samples", &WickPairsSpec::samples, detail::samples_bounds, "line points per panel"},
        {"markers", &WickPairsSpec::markers, detail::markers_bounds, "RK4 dots per image"},
        {"sweep", &WickPairsSpec::sweep, Bounds::closed(2, 200),
         "energies per regime in the summary panel"},
        {"escape_level", &WickPairsSpec::escape_level, Bounds::closed(10, 1e15),
         "\\|Q\\| at which the RK4 image has escaped"},
        {"spectrum_floor", &WickPairsSpec::spectrum_floor, Bounds::closed(1e-16, 1e-2),
         "harmonics drawn down to this fraction of the largest"},
    };
    return table;
}

void read_spec(MapReader& top, WickPairsSpec& spec) {
    spec.rows = detail::read_items<WickPairsRow>(
        top, "rows", "row", 1, 8, "{regime: single_well, epsilon: 0.5}", true, read_row);
    read_keys(top, WickPairsSpec::keys(), spec);
    check_escape_level(top, spec);
}

// The RK4 images follow the local time scale (about 2.5e4 steps each to |Q| = 1e15, the
// largest escape level): at most 8 rows of 201 images, 4e7 steps, far under the budget
// whatever the keys say.
Work work(const WickPairsSpec& spec, const FigureSettings&) {
    Work w;
    for (const WickPairsRow& r : spec.rows) w.text_code_points.value += code_points(r.label);
    w.text_code_points.keys = {"rows"};
    return w;
}

}  // namespace quartic::report
