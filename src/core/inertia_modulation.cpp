// SPDX-License-Identifier: BSD-3-Clause
#include "core/inertia_modulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/detail/messages.hpp"
#include "core/detail/rk4_grid.hpp"
#include "core/attitude.hpp"
#include "core/elliptic.hpp"

namespace quartic::core {

namespace {

constexpr const char* schedule_fn = "quartic::core::ShapeSchedule";

// The ramp's value and slope at s ∈ [0, 1].
std::array<double, 2> ramp_at(Ramp r, double s) {
    switch (r) {
    case Ramp::linear: return {s, 1};
    case Ramp::smoothstep: return {s * s * (3 - 2 * s), 6 * s * (1 - s)};
    case Ramp::cosine: {
        const double pi = std::numbers::pi;
        return {(1 - std::cos(pi * s)) / 2, pi * std::sin(pi * s) / 2};
    }
    }
    return {s, 1};
}

void check_segments(const BodyFamily& f, const std::vector<Deployment>& seg) {
    if (f.sweep() == Sweep::energy_ratio)
        throw detail::domain_error(schedule_fn,
                                   "needs a family that moves masses, not an "
                                   "energy sweep");
    if (seg.empty()) throw detail::domain_error(schedule_fn, "needs at least one segment");
    for (std::size_t i = 0; i < seg.size(); ++i) {
        const Deployment& d = seg[i];
        if (!(d.t0 >= 0) || !(d.t1 > d.t0) || !std::isfinite(d.t1))
            throw detail::domain_error(schedule_fn, "needs 0 <= t0 < t1, finite; got t0 =", d.t0,
                                       "t1 =", d.t1);
        if (i > 0 && !(d.t0 >= seg[i - 1].t1))
            throw detail::domain_error(schedule_fn,
                                       "needs segments in order, not overlapping; "
                                       "got t0 =",
                                       d.t0, "before the previous t1 =", seg[i - 1].t1);
        if (i > 0 && d.p0 != seg[i - 1].p1)
            throw detail::domain_error(schedule_fn,
                                       "needs each segment to start where the one "
                                       "before ends; got p0 =",
                                       d.p0, "after p1 =", seg[i - 1].p1);
        f.at(d.p0);  // inside the geometry (throws)
        f.at(d.p1);
    }
}

}  // namespace

std::string_view to_string(Ramp r) {
    switch (r) {
    case Ramp::linear: return "linear";
    case Ramp::smoothstep: return "smoothstep";
    case Ramp::cosine: return "cosine";
    }
    return "?";
}

ShapeSchedule::ShapeSchedule(BodyFamily family, std::vector<Deployment> segments)
    : family_(std::move(family)), segments_(std::move(segments)) {
    check_segments(family_, segments_);
}

std::vector<ShapeSchedule::Piece> ShapeSchedule::pieces(double end) const {
    std::vector<Piece> out;
    double at = 0, held = segments_.front().p0;
    for (std::size_t i = 0; i < segments_.size() && at < end; ++i) {
        const Deployment& d = segments_[i];
        if (d.t0 > at) out.push_back({at, std::min(d.t0, end), -1, held});
        if (d.t0 < end) out.push_back({d.t0, std::min(d.t1, end), int(i), 0});
        at = d.t1;
        held = d.p1;
    }
    if (end > at) out.push_back({at, end, -1, held});
    return out;
}

namespace {

// The parameter and its rate on a piece, at any t (a ramp extended past its ends).
std::array<double, 2> parameter_on(const std::vector<Deployment>& seg,
                                   const ShapeSchedule::Piece& piece, double t) {
    if (piece.segment < 0) return {piece.held, 0};
    const Deployment& d = seg[std::size_t(piece.segment)];
    const std::array<double, 2> r = ramp_at(d.ramp, (t - d.t0) / (d.t1 - d.t0));
    return {d.p0 + (d.p1 - d.p0) * r[0], (d.p1 - d.p0) / (d.t1 - d.t0) * r[1]};
}

}  // namespace

Vec3 ShapeSchedule::moments_on(const Piece& piece, double t) const {
    return family_.at(parameter_on(segments_, piece, t)[0]).inertia;
}

Vec3 ShapeSchedule::moments_rate_on(const Piece& piece, double t) const {
    const std::array<double, 2> p = parameter_on(segments_, piece, t);
    Vec3 d = family_.moments_derivative(p[0]);
    for (double& x : d) x *= p[1];
    return d;
}

namespace {

// The piece that holds t (at a cut, the one that starts there).
ShapeSchedule::Piece piece_at(const ShapeSchedule& s, double t) {
    const std::vector<ShapeSchedule::Piece> all = s.pieces(std::max(t, s.segments().back().t1) + 1);
    for (const ShapeSchedule::Piece& p : all)
        if (t < p.b) return p;
    return all.back();
}

}  // namespace

double ShapeSchedule::parameter(double t) const {
    return parameter_on(segments_, piece_at(*this, std::max(t, 0.0)), t)[0];
}

double ShapeSchedule::parameter_rate(double t) const {
    return parameter_on(segments_, piece_at(*this, std::max(t, 0.0)), t)[1];
}

Vec3 ShapeSchedule::moments(double t) const { return family_.at(parameter(t)).inertia; }

Vec3 ShapeSchedule::moments_rate(double t) const {
    return moments_rate_on(piece_at(*this, std::max(t, 0.0)), t);
}

namespace {

// ω, the time τ from the piece's start, the work W and the attitude q (w, x, y, z), as
// one state.
using State = std::array<double, 9>;

// I ω' = −İ ω − ω × (I ω); (ω × I ω)_1 = (I3 − I2) ω2 ω3 and cyclically. W' = −½ ωᵀ İ ω.
// q' = ½ q ⊗ (0, ω), body to inertial.
struct ModulatedSystem {
    const ShapeSchedule* schedule;
    ShapeSchedule::Piece piece;
    void operator()(const State& s, State& ds) const {
        const double t = piece.a + s[3];
        const Vec3 I = schedule->moments_on(piece, t), dI = schedule->moments_rate_on(piece, t);
        const double w1 = s[0], w2 = s[1], w3 = s[2];
        ds[0] = ((I[1] - I[2]) * w2 * w3 - dI[0] * w1) / I[0];
        ds[1] = ((I[2] - I[0]) * w3 * w1 - dI[1] * w2) / I[1];
        ds[2] = ((I[0] - I[1]) * w1 * w2 - dI[2] * w3) / I[2];
        ds[3] = 1;
        ds[4] = -0.5 * (dI[0] * w1 * w1 + dI[1] * w2 * w2 + dI[2] * w3 * w3);
        const double qw = s[5], qx = s[6], qy = s[7], qz = s[8];
        ds[5] = -(qx * w1 + qy * w2 + qz * w3) / 2;
        ds[6] = (qw * w1 + qy * w3 - qz * w2) / 2;
        ds[7] = (qw * w2 + qz * w1 - qx * w3) / 2;
        ds[8] = (qw * w3 + qx * w2 - qy * w1) / 2;
    }
};

void check_run(const Vec3& omega0, std::span<const double> times, double dt) {
    constexpr const char* fn = "quartic::core::rk4_modulated_body";
    detail::require_step(dt, "rk4_modulated_body");
    for (double w : omega0)
        if (!std::isfinite(w)) throw detail::domain_error(fn, "needs a finite omega0; got", w);
    if (omega0[0] == 0 && omega0[1] == 0 && omega0[2] == 0)
        throw detail::domain_error(fn, "needs a nonzero omega0");
    for (std::size_t i = 0; i < times.size(); ++i)
        if (!(times[i] >= 0) || !std::isfinite(times[i]) || (i > 0 && !(times[i] > times[i - 1])))
            throw detail::domain_error(fn, "needs finite, non-negative, increasing times; got",
                                       times[i]);
}

}  // namespace

namespace {

// One piece [a, b] of the run in whole steps of at most dt from the state s at a: the
// samples `which` (times in [a, b]) into out; returns the state at b.
State run_piece(const ShapeSchedule& schedule, State s, const ShapeSchedule::Piece& piece,
                double dt, std::span<const double> times, const std::vector<std::size_t>& which,
                ModulatedTrajectory& out) {
    const double a = piece.a, b = piece.b;
    const double h = (b - a) / std::max(1.0, std::ceil((b - a) / dt));
    out.dt = std::max(out.dt, h);
    std::vector<double> rel;
    for (std::size_t k : which) rel.push_back(times[k] - a);
    rel.push_back(b - a);  // the state at the cut, the next piece's start
    State end = s;
    s[3] = 0;
    detail::sample_rk4<detail::CompensatedRK4<State>>(
        ModulatedSystem{&schedule, piece}, s, rel, h, [&](std::size_t i, const State& v) {
            if (i + 1 == rel.size()) {
                end = v;
                return;
            }
            const std::size_t k = which[i];
            out.omega[k] = {v[0], v[1], v[2]};
            out.moments[k] = schedule.moments(times[k]);
            out.work[k] = v[4];
            const double n = std::sqrt(v[5] * v[5] + v[6] * v[6] + v[7] * v[7] + v[8] * v[8]);
            out.orientation[k] = {v[5] / n, v[6] / n, v[7] / n, v[8] / n};
        });
    return end;
}

}  // namespace

ModulatedTrajectory rk4_modulated_body(const ShapeSchedule& schedule, const Vec3& omega0,
                                       std::span<const double> times, double dt) {
    check_run(omega0, times, dt);
    ModulatedTrajectory out;
    out.t.assign(times.begin(), times.end());
    out.omega.assign(times.size(), omega0);
    out.moments.assign(times.size(), schedule.moments(0));
    out.work.assign(times.size(), 0.0);
    // R(0) of the torque-free body at the start: L along the inertial Z axis.
    const Quaternion q0 = TorqueFreeAttitude(schedule.moments(0), omega0).orientation(0);
    out.orientation.assign(times.size(), q0);
    if (times.empty() || times.back() == 0) return out;
    State s{omega0[0], omega0[1], omega0[2], 0, 0, q0.w, q0.x, q0.y, q0.z};
    const std::vector<ShapeSchedule::Piece> pieces = schedule.pieces(times.back());
    std::size_t next = 0;  // the first sample not yet taken
    for (std::size_t c = 0; c < pieces.size(); ++c) {
        const bool last = c + 1 == pieces.size();
        std::vector<std::size_t> which;
        for (; next < times.size() && (last || times[next] < pieces[c].b); ++next)
            which.push_back(next);
        s = run_piece(schedule, s, pieces[c], dt, times, which, out);
    }
    return out;
}

InstantTaxonomy instant_taxonomy(const Vec3& inertia, const Vec3& omega,
                                 double separatrix_tolerance) {
    InstantTaxonomy x;
    std::array<int, 3> idx{0, 1, 2};
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return inertia[a] > inertia[b]; });
    for (int r = 0; r < 3; ++r) x.by_rank[std::size_t(r)] = idx[std::size_t(r)] + 1;
    const double I1 = inertia[idx[0]], I2 = inertia[idx[1]], I3 = inertia[idx[2]];
    // 2 E I_k − L² = Σ I_i ω_i² (I_k − I_i): the term i = k vanishes exactly.
    double twoE = 0, a1 = 0, a2 = 0, a3 = 0;
    for (int i = 0; i < 3; ++i) {
        const double q = inertia[i] * omega[i] * omega[i];
        twoE += q;
        x.L2 += inertia[i] * q;
        a1 += q * (I1 - inertia[i]);
        a2 += q * (I2 - inertia[i]);
        a3 += q * (inertia[i] - I3);
    }
    x.E = twoE / 2;
    x.delta = a2 / x.L2;
    const double P = I1 * I2 * I3;
    x.C1 = (I1 - I2) / P * a3;  // eq:C1C3: (L² − 2 E I3) = Σ I_i ω_i² (I_i − I3)
    x.C3 = (I2 - I3) / P * a1;  //          (2 E I1 − L²) = Σ I_i ω_i² (I1 − I_i)
    const double Cmax = std::max(x.C1, x.C3), Cmin = std::min(x.C1, x.C3);
    const bool sep = std::abs(x.delta) <= separatrix_tolerance || !(Cmax > 0);
    if (sep) {
        x.T = std::numeric_limits<double>::infinity();
        x.k = 1;
        return x;
    }
    // C1 − C3 = −δ L² (I1 − I3)/(I1 I2 I3), so k'² = |C1 − C3|/Cmax without cancellation.
    const double kp2 = std::abs(x.delta) * x.L2 * (I1 - I3) / P / Cmax;
    x.k = std::sqrt(Cmin / Cmax);
    x.T = 4 * complete_K(Cmin / Cmax, kp2) / std::sqrt(Cmax);
    x.Omega0 = 2 * std::numbers::pi / x.T;
    x.dc_rank = x.delta < 0 ? 1 : 3;
    x.dc_axis = x.by_rank[std::size_t(x.dc_rank - 1)];
    return x;
}

namespace {

// The user axis (0..2) of the median moment.
std::size_t median_axis(const Vec3& I) {
    std::array<std::size_t, 3> idx{0, 1, 2};
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t a, std::size_t b) { return I[a] > I[b]; });
    return idx[1];
}

}  // namespace

double flip_amplitude(const Vec3& inertia, const Vec3& omega) {
    const InstantTaxonomy x = instant_taxonomy(inertia, omega, 0);
    const double I1 = inertia[std::size_t(x.by_rank[0] - 1)],
                 I2 = inertia[std::size_t(x.by_rank[1] - 1)],
                 I3 = inertia[std::size_t(x.by_rank[2] - 1)];
    // 2 E I1 − L² = Σ I_i ω_i² (I1 − I_i) and L² − 2 E I3 = Σ I_i ω_i² (I_i − I3), without
    // cancellation (as instant_taxonomy).
    double a1 = 0, a3 = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        const double q = inertia[i] * omega[i] * omega[i];
        a1 += q * (I1 - inertia[i]);
        a3 += q * (inertia[i] - I3);
    }
    double m2 = 1;
    if (I1 > I2) m2 = std::min(m2, a1 * I2 / (I1 - I2) / x.L2);
    if (I2 > I3) m2 = std::min(m2, a3 * I2 / (I2 - I3) / x.L2);
    return std::sqrt(std::max(m2, 0.0));
}

std::vector<double> flip_times(std::span<const double> t, std::span<const Vec3> moments,
                               std::span<const Vec3> omega, double level) {
    constexpr const char* fn = "quartic::core::flip_times";
    if (moments.size() != t.size() || omega.size() != t.size())
        throw detail::domain_error(fn, "needs as many moments and rates as times; got", t.size(),
                                   moments.size(), omega.size());
    if (!(level > 0 && level < 1))
        throw detail::domain_error(fn, "needs a level in (0, 1); got", level);
    // L_mid / |L| at each sample, and its sign changes with the largest |L_mid| / |L| of the
    // stretch before each.
    std::vector<double> m(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Vec3& I = moments[i];
        const Vec3& w = omega[i];
        const double L = std::hypot(I[0] * w[0], I[1] * w[1], I[2] * w[2]);
        const std::size_t a = median_axis(I);
        m[i] = I[a] * w[a] / L;
    }
    std::vector<double> at, before;  // the sign changes, the extreme of the stretch before
    double extreme = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        extreme = std::max(extreme, std::abs(m[i]));
        if (i + 1 == t.size() || m[i] == 0 || (m[i] < 0) == (m[i + 1] < 0)) continue;
        at.push_back(t[i] + (t[i + 1] - t[i]) * m[i] / (m[i] - m[i + 1]));
        before.push_back(extreme);
        extreme = 0;
    }
    before.push_back(extreme);  // the stretch after the last sign change
    std::vector<double> out;
    for (std::size_t k = 0; k < at.size(); ++k)
        if (before[k] >= level && before[k + 1] >= level) out.push_back(at[k]);
    return out;
}

}  // namespace quartic::core
