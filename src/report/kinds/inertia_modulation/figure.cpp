// SPDX-License-Identifier: BSD-3-Clause
// Inertia modulation of sec:spacecraft, "Parity selection gives engineering leverage" B:
// a body whose masses move on a schedule, RK4 of I ω' = −İ ω − ω × (I ω)
// (core/inertia_modulation.hpp), with three checks (|I ω| kept, the energy balanced by the
// work of the internal forces, the spectral motion after the last segment) and the
// taxonomy of every instant: δ, T and the axis that carries the DC term (docs/design.md
// §2, "Inertia modulation"). Per row: ω(t) with the deployments shaded and the flips
// marked, δ(t) against the separatrix, T(t) with the measured flip interval.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/flip_timing.hpp"
#include "core/grid.hpp"
#include "report/experiment.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
#include "report/json.hpp"
#include "report/kinds/inertia_modulation/spec.hpp"
#include "report/kinds/inertia_modulation/view.hpp"

namespace quartic::report {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double norm(const core::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double energy(const core::Vec3& I, const core::Vec3& w) {
    return 0.5 * (I[0] * w[0] * w[0] + I[1] * w[1] * w[1] + I[2] * w[2] * w[2]);
}

double momentum(const core::Vec3& I, const core::Vec3& w) {
    return norm({I[0] * w[0], I[1] * w[1], I[2] * w[2]});
}

std::size_t index_of(const std::vector<double>& t, double x) {
    return std::size_t(std::lower_bound(t.begin(), t.end(), x) - t.begin());
}

void measure_checks(ModulationRowResult& r) {
    const double L0 = momentum(r.moments[0], r.omega[0]);
    const double E0 = energy(r.moments[0], r.omega[0]);
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        r.L_drift = std::max(r.L_drift, std::abs(momentum(r.moments[i], r.omega[i]) - L0) / L0);
        const double dE = energy(r.moments[i], r.omega[i]) - E0;
        r.energy_balance = std::max(r.energy_balance, std::abs(dE - r.work[i]) / E0);
    }
    r.energy_change = (energy(r.moments.back(), r.omega.back()) - E0) / E0;
}

// After each segment until the next (or the end): RK4's flip interval from the state at
// t1 with the moments of t1, against T/2 there.
void measure_segments(const InertiaModulationSpec& spec, const ModulationRow& row,
                      ModulationRowResult& r) {
    for (std::size_t s = 0; s < row.schedule.size(); ++s) {
        const core::Deployment& d = row.schedule[s];
        const double until = s + 1 < row.schedule.size() ? row.schedule[s + 1].t0 : row.t_end;
        const std::size_t a = index_of(r.t, d.t0), b = index_of(r.t, d.t1);
        const double amplitude = core::flip_amplitude(r.moments[b], r.omega[b]);
        ModulationSegment seg{d, r.taxonomy[a], r.taxonomy[b], amplitude, nan, nan};
        r.segments.push_back(seg);
        if (amplitude < spec.flip_level) continue;  // a wobble: no flips to time
        r.segments.back().flip_interval_exact = r.taxonomy[b].T / 2;
        try {
            r.segments.back().flip_interval_rk4 =
                core::rk4_flip_timing(r.moments[b], r.omega[b], r.dt, until - d.t1).flip_interval;
        } catch (const core::DomainError&) {
            // fewer than three sign changes before the next segment, or a symmetric top
        }
    }
}

// The spectral motion from the RK4 state at the last t1, against RK4 after it.
void measure_after(const ModulationRow& row, ModulationRowResult& r) {
    const std::size_t k = index_of(r.t, row.schedule.back().t1);
    const core::TorqueFreeBody body(r.moments[k], r.omega[k]);
    const double scale = norm(r.omega[k]);
    for (std::size_t i = k; i < r.t.size(); ++i) {
        const core::Vec3 e = body.omega(r.t[i] - r.t[k]);
        const core::Vec3& w = r.omega[i];
        r.after_error =
            std::max(r.after_error, norm({e[0] - w[0], e[1] - w[1], e[2] - w[2]}) / scale);
    }
}

ModulationRowResult compute_row(const InertiaModulationSpec& spec, const ModulationRow& row) {
    std::vector<double> cuts;
    for (const core::Deployment& d : row.schedule) {
        cuts.push_back(d.t0);
        cuts.push_back(d.t1);
    }
    const std::vector<double> views = view_times_of(row);
    cuts.insert(cuts.end(), views.begin(), views.end());
    const std::vector<double> times =
        detail::merged(core::linear_grid(0, row.t_end, spec.samples), cuts);
    const core::ModulatedTrajectory m =
        core::rk4_modulated_body(row.shape(), row.omega, times, row_step(spec, row));
    ModulationRowResult r;
    r.t = m.t;
    r.omega = m.omega;
    r.moments = m.moments;
    r.work = m.work;
    r.orientation = m.orientation;
    r.dt = m.dt;
    for (double v : views) r.view_samples.push_back(index_of(r.t, v));
    if (spec.filmstrip || !spec.animation.empty()) {
        r.view = detail::modulation_view_body(row);
        std::vector<core::Matrix3> R;
        for (const core::Quaternion& q : r.orientation) R.push_back(core::rotation_matrix(q));
        r.camera = detail::modulation_camera(*r.view, R);
    }
    for (std::size_t i = 0; i < r.t.size(); ++i)
        r.taxonomy.push_back(
            core::instant_taxonomy(r.moments[i], r.omega[i], spec.separatrix_tolerance));
    r.flips = core::flip_times(r.t, r.moments, r.omega, spec.flip_level);
    measure_checks(r);
    measure_segments(spec, row, r);
    measure_after(row, r);
    return r;
}

}  // namespace

InertiaModulationResult compute(const Experiment&, const InertiaModulationSpec& spec) {
    InertiaModulationResult r;
    for (const ModulationRow& row : spec.rows) r.rows.push_back(compute_row(spec, row));
    return r;
}

// ---------------------------------------------------------------- JSON

namespace {

const char* const rank_name[] = {"major", "intermediate", "minor"};

Json branch_json(const core::InstantTaxonomy& x) {
    if (x.dc_axis == 0) return Json::object({{"axis", nullptr}, {"rank", "separatrix"}});
    return Json::object({{"axis", x.dc_axis}, {"rank", rank_name[x.dc_rank - 1]}});
}

// x, y, z, w (scalar last, w >= 0), as the attitude command and quartic.attitude give it.
Json quaternion_json(core::Quaternion q) {
    if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};
    return Json::array({q.x, q.y, q.z, q.w});
}

Json samples_json(const ModulationRowResult& r) {
    Json t = Json::array(), w = Json::array(), I = Json::array(), delta = Json::array(),
         T = Json::array(), branch = Json::array(), q = Json::array();
    for (std::size_t i = 0; i < r.t.size(); ++i) {
        t.push_back(r.t[i]);
        q.push_back(quaternion_json(r.orientation[i]));
        w.push_back(detail::vec_json(r.omega[i]));
        I.push_back(detail::vec_json(r.moments[i]));
        delta.push_back(r.taxonomy[i].delta);
        T.push_back(r.taxonomy[i].T);
        branch.push_back(branch_json(r.taxonomy[i]));
    }
    return Json::object({{"t", std::move(t)},
                         {"omega", std::move(w)},
                         {"moments", std::move(I)},
                         {"delta", std::move(delta)},
                         {"T", std::move(T)},
                         {"branch", std::move(branch)},
                         {"quaternion", std::move(q)}});
}

// The filmstrip's instants as the attitude kind gives its panels: the time, ω, the body
// axes 1, 2, 3 in the inertial frame (columns of R, user order) and their components
// along L, with the principal rank of each axis at that instant.
Json frames_json(const ModulationRowResult& r) {
    Json out = Json::array();
    for (std::size_t i : r.view_samples) {
        const core::Matrix3 R = core::rotation_matrix(r.orientation[i]);
        Json axes = Json::array(), along = Json::array(), principal = Json::array();
        const std::array<int, 3>& by_rank = r.taxonomy[i].by_rank;
        for (std::size_t a = 0; a < 3; ++a) {
            axes.push_back(Json::array({R[0][a], R[1][a], R[2][a]}));
            along.push_back(R[2][a]);
            principal.push_back(
                int(std::find(by_rank.begin(), by_rank.end(), int(a) + 1) - by_rank.begin()) + 1);
        }
        out.push_back(Json::object({{"t", r.t[i]},
                                    {"omega", detail::vec_json(r.omega[i])},
                                    {"axes", std::move(axes)},
                                    {"along_L", std::move(along)},
                                    {"principal", std::move(principal)}}));
    }
    return out;
}

Json numbers_json(const std::vector<double>& v) {
    Json out = Json::array();
    for (double x : v) out.push_back(x);
    return out;
}

Json segments_json(const ModulationRowResult& r) {
    Json out = Json::array();
    for (const ModulationSegment& s : r.segments)
        out.push_back(Json::object({{"t0", s.deployment.t0},
                                    {"t1", s.deployment.t1},
                                    {"p0", s.deployment.p0},
                                    {"p1", s.deployment.p1},
                                    {"ramp", core::to_string(s.deployment.ramp)},
                                    {"branch_before", branch_json(s.before)},
                                    {"branch_after", branch_json(s.after)},
                                    {"flip_amplitude", s.flip_amplitude},
                                    {"flip_interval_rk4", s.flip_interval_rk4},
                                    {"flip_interval_exact", s.flip_interval_exact}}));
    return out;
}

Json row_json(const ModulationRow& row, const ModulationRowResult& r) {
    return Json::object({{"label", row.label},
                         {"body", Json::object({{"sweep", core::to_string(row.sweep)},
                                                {"moments", detail::vec_json(row.moments)},
                                                {"axis", row.axis},
                                                {"mass", row.mass},
                                                {"hub_radius", row.hub_radius},
                                                {"omega", detail::vec_json(row.omega)}})},
                         {"dt", r.dt},
                         {"samples", samples_json(r)},
                         {"segments", segments_json(r)},
                         {"flips", numbers_json(r.flips)},
                         {"frames", frames_json(r)},
                         {"L_drift", r.L_drift},
                         {"energy_balance", r.energy_balance},
                         {"energy_change", r.energy_change},
                         {"after_error", r.after_error}});
}

std::string row_name(const ModulationRow& row, std::size_t i) {
    return row.label.empty() ? fmt::format("row {}", i + 1) : row.label;
}

}  // namespace

Json figure_data(const Experiment&, const InertiaModulationSpec& spec,
                 const InertiaModulationResult& r) {
    Json rows = Json::array();
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        rows.push_back(row_json(spec.rows[i], r.rows[i]));
    return Json::object({{"separatrix_tolerance", spec.separatrix_tolerance},
                         {"flip_level", spec.flip_level},
                         {"rows", std::move(rows)}});
}

std::vector<Metric> figure_metrics(const Experiment&, const InertiaModulationSpec& spec,
                                   const InertiaModulationResult& r) {
    std::vector<Metric> out;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
        const std::string name = row_name(spec.rows[i], i);
        const ModulationRowResult& x = r.rows[i];
        out.push_back({name + ": drift of |I ω|, change / |I ω|", x.L_drift, L_drift_tolerance, 0});
        out.push_back({name + ": energy balance, |E − E(0) − ∫ −½ ωᵀ İ ω dt| / E(0)",
                       x.energy_balance, energy_balance_tolerance, 0});
        out.push_back({name + ": after the last segment, |ω spectral − RK4| / |ω|", x.after_error,
                       after_error_tolerance, x.L_drift});
    }
    return out;
}

}  // namespace quartic::report
