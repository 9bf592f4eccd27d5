// kind: wick_pairs, read and checked against the physics: every row must be a bound
// periodic motion of its regime (templates/SCHEMA.md).
#include "report/kinds/wick_pairs.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/wick.hpp"
#include "report/kinds/quartic_case.hpp"

namespace quartic::report {

const std::vector<WickRegime>& wick_regimes() {
    const double inf = std::numeric_limits<double>::infinity();
    static const std::vector<WickRegime> regimes{
        {"single_well", {1, 1}, "epsilon > 0", 0, inf},
        {"pure_quartic", {1, 0}, "epsilon > 0", 0, inf},
        {"double_well_over", {1, -1}, "epsilon > 0 (over the barrier)", 0, inf},
        {"double_well_inside", {1, -1}, "-1/2 < epsilon < 0 (inside one well)", -0.5, 0},
        {"barrier_well", {-1, 1}, "0 < epsilon < 1/2 (between the barriers)", 0, 0.5},
        {"harmonic", {0, 1}, "epsilon > 0", 0, inf},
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
        core::wick_image(u, eps);
    } catch (const core::DomainError& e) {
        return e.what();
    }
    return {};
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
}

// The RK4 images follow the local time scale (about 2.5e4 steps each to |Q| = 1e15, the
// largest escape level): at most 8 rows of 201 images, 4e7 steps, far under the budget
// whatever the keys say.
Work work(const WickPairsSpec& spec) {
    Work w;
    for (const WickPairsRow& r : spec.rows) w.text_code_points.value += code_points(r.label);
    w.text_code_points.keys = {"rows"};
    return w;
}

}  // namespace quartic::report
