// SPDX-License-Identifier: BSD-3-Clause
// kind: motifs, read and checked: each energy on its side of its separatrix, the near one
// nearer than the far one (templates/SCHEMA.md).
#include <cmath>

#include <fmt/format.h>

#include "core/motion.hpp"
#include "core/pendulum.hpp"
#include "core/rk4.hpp"
#include "core/taxonomy.hpp"
#include "report/diagnostics.hpp"
#include "report/kinds/motifs/spec.hpp"

namespace quartic::report {
namespace {

// lo < x < hi
Bounds open(double lo, double hi) { return {lo, hi, true, true}; }

void require_nearer(MapReader& top, const char* near, double near_value, const char* across,
                    double across_value) {
    if (near_value < across_value) return;
    top.diagnostics().error(top.key_position(across),
                            fmt::format("expected '{}' farther across the separatrix than "
                                        "'{}' = {}, got {}",
                                        across, near, near_value, across_value));
}

}  // namespace

const KeyTable<MotifsSpec>& MotifsSpec::keys() {
    static const KeyTable<MotifsSpec> table{
        {"omega0", &MotifsSpec::omega0, Bounds::closed(1e-3, 1e3), "the pendulum's ω0"},
        {"pendulum_inside", &MotifsSpec::pendulum_inside, open(0, 1),
         "libration: E/(2ω0²), below the separatrix"},
        {"pendulum_near", &MotifsSpec::pendulum_near, open(1, 1e6),
         "rotation just across: E/(2ω0²)"},
        {"pendulum_across", &MotifsSpec::pendulum_across, open(1, 1e6),
         "rotation well across: E/(2ω0²), above pendulum_near"},
        {"quartic_inside", &MotifsSpec::quartic_inside, open(-0.5, 0), "(+1, −1) in one well: ε"},
        {"quartic_near", &MotifsSpec::quartic_near, open(0, 1e6), "(+1, −1) just crossing: ε"},
        {"quartic_across", &MotifsSpec::quartic_across, open(0, 1e6),
         "(+1, −1) well crossing: ε, above quartic_near"},
        {"window", &MotifsSpec::window, Bounds::above_up_to(0, 1000),
         "the time axis in Ω_L t (pendulum ω0 t)"},
        {"frequency_max", &MotifsSpec::frequency_max, Bounds::above_up_to(0, 100),
         "the frequency axes in ω/Ω_L (pendulum ω/ω0)"},
        {"samples", &MotifsSpec::samples, detail::samples_bounds, "line points per motion"},
        {"markers", &MotifsSpec::markers, detail::markers_bounds, "RK4 dots per motion"},
        {"harmonics", &MotifsSpec::harmonics, Bounds::closed(1, 100),
         "lines per motion listed in the JSON"},
        {"kernel_samples", &MotifsSpec::kernel_samples, detail::samples_bounds,
         "points per kernel"},
        {"dt", &MotifsSpec::dt, detail::dt_bounds, "the RK4 step", {}, "the core's choice"},
    };
    return table;
}

void read_spec(MapReader& top, MotifsSpec& spec) {
    read_keys(top, MotifsSpec::keys(), spec);
    require_nearer(top, "pendulum_near", spec.pendulum_near, "pendulum_across",
                   spec.pendulum_across);
    require_nearer(top, "quartic_near", spec.quartic_near, "quartic_across", spec.quartic_across);
}

// Six integrations over the window, each at dt or the core's step at its start
// (the canonical starts: the pendulum's (0, 2ω0√e), the quartic's (√A1, 0)).
Work work(const MotifsSpec& spec, const FigureSettings&) {
    Work w;
    const double w0 = spec.omega0;
    for (const double e : {spec.pendulum_inside, spec.pendulum_near, spec.pendulum_across}) {
        const double h =
            spec.dt.value_or(core::default_pendulum_step(w0, 0, 2 * w0 * std::sqrt(e)));
        w.rk4_steps.value += spec.window / w0 / h;
    }
    const core::Quartic u = core::backbone_quartic({1, -1});
    for (const double eps : {spec.quartic_inside, spec.quartic_near, spec.quartic_across}) {
        const core::Motion m = core::Motion::canonical(u, eps);
        const double h = spec.dt.value_or(core::default_rk4_step(u, m.position(0), m.velocity(0)));
        w.rk4_steps.value += spec.window / m.params().Omega_L / h;
    }
    w.rk4_steps.keys = {"window", "dt", "pendulum_near", "quartic_near"};
    return w;
}

}  // namespace quartic::report
