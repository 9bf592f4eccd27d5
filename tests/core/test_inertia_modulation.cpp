// SPDX-License-Identifier: BSD-3-Clause
// Inertia modulation (core/inertia_modulation.hpp) against laws the integrator does not
// use: |I ω| is conserved (L fixed in space), E(t) − E(0) equals the work −½ ωᵀ İ ω
// integrated by Simpson's rule over the samples, constant moments give the exact spectral
// (Jacobi) motion of TorqueFreeBody, and after the last segment the spectral motion
// started from the RK4 state follows RK4; the attitude keeps L = |L| e_Z in space and is
// TorqueFreeAttitude's at constant moments. The instantaneous taxonomy against
// TorqueFreeBody's invariants and the symmetric top's precession.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/attitude.hpp"
#include "core/error.hpp"
#include "core/inertia_modulation.hpp"

using namespace quartic::core;

namespace {

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

Vec3 momentum(const Vec3& I, const Vec3& w) { return {I[0] * w[0], I[1] * w[1], I[2] * w[2]}; }

double energy(const Vec3& I, const Vec3& w) {
    return 0.5 * (I[0] * w[0] * w[0] + I[1] * w[1] * w[1] + I[2] * w[2] * w[2]);
}

std::vector<double> grid(double end, int n) {
    std::vector<double> t;
    for (int i = 0; i <= n; ++i) t.push_back(end * i / n);
    return t;
}

// (5, 4, 2) → (5, 5.5, 3.5): tip masses 0.75 each along axis 1 out to length 1.
ShapeSchedule toward_separatrix(Ramp ramp) {
    return ShapeSchedule(BodyFamily::appendage(Sweep::tip_mass_pair, {5, 4, 2}, 1, 0.75, 0,
                                               SpinHold::omega, {1, 0, 0}),
                         {{2, 8, 0, 1, ramp}});
}

}  // namespace

TEST_CASE("The family's dI/dp is the derivative of its moments", "[inertia_modulation]") {
    for (Sweep s : {Sweep::moving_mass, Sweep::rod_pair, Sweep::tip_mass_pair}) {
        const BodyFamily f =
            BodyFamily::appendage(s, {3, 2, 1}, 2, 0.3, 0.4, SpinHold::omega, {1, 0, 0});
        const double p = 0.7, h = 1e-5;
        const Vec3 d = f.moments_derivative(p);
        for (int i = 0; i < 3; ++i) {
            const double fd = (f.at(p + h).inertia[i] - f.at(p - h).inertia[i]) / (2 * h);
            CHECK(d[i] == Approx(fd).epsilon(1e-8).margin(1e-12));
        }
    }
}

TEST_CASE("Modulated RK4 keeps |I ω| and balances the energy against the work",
          "[inertia_modulation]") {
    for (Ramp ramp : {Ramp::linear, Ramp::smoothstep, Ramp::cosine}) {
        INFO("ramp " << to_string(ramp));
        const ShapeSchedule s = toward_separatrix(ramp);
        const Vec3 w0{1, 0.05, 0.08};
        const std::vector<double> t = grid(12, 12000);
        const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 1e-3);
        const double L0 = norm(momentum(s.moments(0), w0)), E0 = energy(s.moments(0), w0);
        double drift = 0, balance = 0, work = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            CHECK(r.moments[i] == s.moments(t[i]));
            drift = std::max(drift, std::abs(norm(momentum(r.moments[i], r.omega[i])) - L0) / L0);
            // Simpson's rule over pairs of intervals of −½ ωᵀ İ ω from the samples (İ at
            // the ends taken from inside the pair: a linear ramp's İ jumps at t0 and t1).
            if (i >= 2 && i % 2 == 0) {
                double f[3];
                for (int j = 0; j < 3; ++j) {
                    const double inside = j == 0 ? 1e-12 : j == 2 ? -1e-12 : 0;
                    const Vec3 dI = s.moments_rate(t[i - 2 + j] + inside);
                    const Vec3& w = r.omega[i - 2 + j];
                    f[j] = -0.5 * (dI[0] * w[0] * w[0] + dI[1] * w[1] * w[1] + dI[2] * w[2] * w[2]);
                }
                work += (t[i] - t[i - 2]) / 6 * (f[0] + 4 * f[1] + f[2]);
                const double dE = energy(r.moments[i], r.omega[i]) - E0;
                balance = std::max(balance, std::abs(dE - work) / E0);
                CHECK(std::abs(r.work[i] - work) <= 1e-9 * E0);
            }
        }
        CHECK(drift <= 1e-10);
        CHECK(balance <= 1e-9);
        // The deployment does work: the energy changes by much more than the tolerance.
        CHECK(std::abs(energy(r.moments.back(), r.omega.back()) - E0) > 1e-3 * E0);
    }
}

TEST_CASE("Constant moments give the exact spectral motion", "[inertia_modulation]") {
    // A segment that moves nothing (p0 = p1): the body is torque-free throughout.
    const ShapeSchedule s(BodyFamily::moving_mass({8, 5, 3}, 3, 0.1, SpinHold::omega, {1, 0, 0}),
                          {{1, 3, 0.5, 0.5, Ramp::linear}});
    const Vec3 I = s.moments(0);
    for (const Vec3 w0 : {Vec3{0.2, 1, 0.1}, Vec3{1, 0.3, 0.4}, Vec3{0.05, 0.3, 1}}) {
        const TorqueFreeBody exact(I, w0);
        const std::vector<double> t = grid(4 * exact.T(), 400);
        const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 1e-3);
        double worst = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            const Vec3 e = exact.omega(t[i]);
            worst = std::max(
                worst, norm({e[0] - r.omega[i][0], e[1] - r.omega[i][1], e[2] - r.omega[i][2]}) /
                           norm(w0));
            CHECK(r.work[i] == 0);
        }
        CHECK(worst <= 1e-10);
    }
}

TEST_CASE("After the last segment the spectral motion from the RK4 state follows RK4",
          "[inertia_modulation]") {
    const ShapeSchedule s = toward_separatrix(Ramp::smoothstep);
    const Vec3 w0{0.2, 0.3, 1};
    std::vector<double> t{8};
    for (int i = 1; i <= 1200; ++i) t.push_back(8 + 0.1 * i);
    const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 1e-3);
    const TorqueFreeBody after(s.moments(8), r.omega[0]);
    CHECK(after.T() < 40);  // the run covers three periods at least
    double worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Vec3 e = after.omega(t[i] - 8);
        worst = std::max(worst,
                         norm({e[0] - r.omega[i][0], e[1] - r.omega[i][1], e[2] - r.omega[i][2]}) /
                             norm(r.omega[0]));
    }
    CHECK(worst <= 1e-9);
}

TEST_CASE("The attitude keeps L fixed in space, and is the exact one at constant moments",
          "[inertia_modulation]") {
    // Modulated: R(t) I(t) ω(t) stays |L| e_Z, the law the integrator does not impose.
    const ShapeSchedule s = toward_separatrix(Ramp::cosine);
    const Vec3 w0{1, 0.2, 0.25};
    const std::vector<double> t = grid(40, 400);
    const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 2e-3);
    const double L = norm(momentum(s.moments(0), w0));
    double worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Vec3 Li =
            multiply(rotation_matrix(r.orientation[i]), momentum(r.moments[i], r.omega[i]));
        worst = std::max(worst, norm({Li[0], Li[1], Li[2] - L}) / L);
    }
    CHECK(worst <= 1e-10);
    // Constant moments: the exact attitude of TorqueFreeAttitude (Landau & Lifshitz §37).
    const ShapeSchedule fixed(
        BodyFamily::moving_mass({8, 5, 3}, 3, 0.1, SpinHold::omega, {1, 0, 0}),
        {{1, 3, 0.5, 0.5, Ramp::linear}});
    const Vec3 w1{0.2, 1, 0.1};
    const TorqueFreeAttitude exact(fixed.moments(0), w1);
    const ModulatedTrajectory c = rk4_modulated_body(fixed, w1, t, 2e-3);
    double angle = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        angle = std::max(angle,
                         rotation_angle(exact.rotation(t[i]), rotation_matrix(c.orientation[i])));
    CHECK(angle <= 1e-9);
}

TEST_CASE("The instantaneous taxonomy is the torque-free body's", "[inertia_modulation]") {
    for (const Vec3 I : {Vec3{8, 5, 3}, Vec3{3, 8, 5}, Vec3{2, 4.5, 6}}) {
        for (const Vec3 w : {Vec3{1, 0.3, 0.2}, Vec3{0.2, 0.3, 1}, Vec3{0.4, 1, 0.5}}) {
            const TorqueFreeBody b(I, w);
            const InstantTaxonomy x = instant_taxonomy(I, w, 1e-12);
            CHECK(x.E == Approx(b.E()).epsilon(1e-14));
            CHECK(x.L2 == Approx(b.L2()).epsilon(1e-14));
            CHECK(x.C1 == Approx(b.C1()).epsilon(1e-12));
            CHECK(x.C3 == Approx(b.C3()).epsilon(1e-12));
            CHECK(x.T == Approx(b.T()).epsilon(1e-12));
            CHECK(x.delta == Approx(energy_ratio(I, w) - 1).margin(1e-15));
            // The DC term: the major axis when C1 > C3, the minor one when C3 > C1.
            const bool major = b.branch() == Branch::c1_greater;
            CHECK(x.dc_rank == (major ? 1 : 3));
            for (const BodyAxis& a : b.axes())
                if (a.principal == x.dc_rank) CHECK(a.axis == x.dc_axis);
        }
    }
}

TEST_CASE("Equal moments are a symmetric top, without a special case", "[inertia_modulation]") {
    // I1 = I2 > I3: ω3 is constant, the pair rotates at (I − I3) ω3 / I.
    const Vec3 I{4, 4, 1.5}, w{0.3, 0.2, 1.1};
    const InstantTaxonomy x = instant_taxonomy(I, w, 1e-12);
    CHECK(x.T == Approx(2 * std::numbers::pi / ((4 - 1.5) * 1.1 / 4)).epsilon(1e-14));
    CHECK(x.k == 0);
    CHECK(x.dc_axis == 3);
    CHECK(x.dc_rank == 3);
    CHECK(x.delta > 0);
    // The separatrix exactly when |δ| is within the tolerance.
    const Vec3 J{5, 4, 2};
    const Vec3 pure{0, 1, 0};
    const InstantTaxonomy s = instant_taxonomy(J, pure, 1e-12);
    CHECK(s.dc_axis == 0);
    CHECK(std::isinf(s.T));
}

TEST_CASE("A schedule refuses gaps, overlaps and energy sweeps", "[inertia_modulation]") {
    const BodyFamily f =
        BodyFamily::appendage(Sweep::rod_pair, {3, 2, 1}, 1, 0.1, 0, SpinHold::omega, {1, 0, 0});
    CHECK_THROWS_AS(ShapeSchedule(f, {}), DomainError);
    CHECK_THROWS_AS(ShapeSchedule(f, {{2, 1, 0, 1, Ramp::linear}}), DomainError);
    CHECK_THROWS_AS(ShapeSchedule(f, {{0, 2, 0, 1, Ramp::linear}, {1, 3, 1, 2, Ramp::linear}}),
                    DomainError);
    CHECK_THROWS_AS(ShapeSchedule(f, {{0, 1, 0, 1, Ramp::linear}, {1, 3, 2, 3, Ramp::linear}}),
                    DomainError);
    CHECK_THROWS_AS(ShapeSchedule(f, {{0, 1, 0, -1, Ramp::linear}}), DomainError);
    CHECK_THROWS_AS(ShapeSchedule(BodyFamily::energy_sweep({3, 2, 1}, 1), {{0, 1, 1, 1.2}}),
                    DomainError);
    const ShapeSchedule s(f, {{1, 2, 0, 1, Ramp::cosine}, {4, 5, 1, 0.5, Ramp::smoothstep}});
    CHECK(s.parameter(0) == 0);
    CHECK(s.parameter(1.5) == Approx(0.5));
    CHECK(s.parameter(3) == 1);
    CHECK(s.parameter(9) == 0.5);
    CHECK(s.parameter_rate(3) == 0);
}

namespace {

// The largest |L_mid| / |L| of the exact motion over one period, on a fine grid.
double sampled_amplitude(const Vec3& I, const Vec3& w0) {
    const TorqueFreeBody b(I, w0);
    const int mid = b.axes()[0].principal == 2 ? 0 : b.axes()[1].principal == 2 ? 1 : 2;
    const double L = std::sqrt(b.L2());
    double m = 0;
    for (int i = 0; i <= 20000; ++i) {
        const Vec3 w = b.omega(b.T() * i / 20000);
        m = std::max(m, std::abs(I[std::size_t(mid)] * w[std::size_t(mid)]) / L);
    }
    return m;
}

}  // namespace

TEST_CASE("flip_amplitude is the largest |L_mid|/|L| of the torque-free motion",
          "[inertia_modulation][flips]") {
    for (const Vec3 I : {Vec3{8, 5, 3}, Vec3{3, 8, 5}, Vec3{5, 4, 2}}) {
        for (const Vec3 w :
             {Vec3{1, 0.3, 0.2}, Vec3{0.2, 0.3, 1}, Vec3{0.4, 1, 0.5}, Vec3{0.05, 1, 0.04}}) {
            INFO("I = " << I[0] << "," << I[1] << "," << I[2] << " w = " << w[0] << "," << w[1]
                        << "," << w[2]);
            CHECK(flip_amplitude(I, w) == Approx(sampled_amplitude(I, w)).epsilon(1e-6));
        }
    }
}

TEST_CASE("Near the separatrix the flips come every T/2 of the exact solution",
          "[inertia_modulation][flips]") {
    // Constant moments (a segment that moves nothing): the torque-free body, whose rate
    // about the intermediate axis changes sign every T/2 (eq:Dzhanibekov_period).
    const ShapeSchedule s(BodyFamily::moving_mass({8, 5, 3}, 3, 0.1, SpinHold::omega, {1, 0, 0}),
                          {{1, 3, 0.5, 0.5, Ramp::linear}});
    const Vec3 I = s.moments(0), w0{0.06, 1, 0.05};
    const TorqueFreeBody exact(I, w0);
    REQUIRE(flip_amplitude(I, w0) > 0.99);
    const std::vector<double> t = grid(5 * exact.T(), 50000);
    const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 1e-3);
    const std::vector<double> f = flip_times(r.t, r.moments, r.omega, std::sqrt(0.5));
    REQUIRE(f.size() >= 9);
    for (std::size_t i = 0; i + 1 < f.size(); ++i)
        CHECK(f[i + 1] - f[i] == Approx(exact.T() / 2).epsilon(1e-6));
}

TEST_CASE("A wobble about a stable axis has no flips, though its L_mid changes sign",
          "[inertia_modulation][flips]") {
    // Far from the separatrix about the major axis: |L_mid|/|L| stays below 1/√2.
    const Vec3 I{5, 4, 2}, w0{1, 0.2, 0.25};
    const ShapeSchedule s(BodyFamily::moving_mass(I, 3, 0.1, SpinHold::omega, {1, 0, 0}),
                          {{1, 3, 0, 0, Ramp::linear}});
    REQUIRE(flip_amplitude(I, w0) < std::sqrt(0.5));
    const TorqueFreeBody exact(I, w0);
    const std::vector<double> t = grid(4 * exact.T(), 4000);
    const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 1e-3);
    int sign_changes = 0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
        sign_changes += (r.omega[i][1] < 0) != (r.omega[i + 1][1] < 0);
    CHECK(sign_changes >= 7);
    CHECK(flip_times(r.t, r.moments, r.omega, std::sqrt(0.5)).empty());
    // A level above the amplitude is met by none, one below it by every sign change.
    CHECK(flip_times(r.t, r.moments, r.omega, 0.5 * flip_amplitude(I, w0)).size() ==
          std::size_t(sign_changes));
}

TEST_CASE("A deployment that carries a flipping body across the separatrix stops its flips",
          "[inertia_modulation][flips]") {
    // Rods along axis 2 extended while the state crosses the 1-3 plane (a flip): energy
    // taken out, the state carried across δ = 0 to a wobble about the major axis 1. Before,
    // flips every T/2 of the start; after, the rate about axis 2 still changes sign every
    // T/2 of the end shape, but there are no flips.
    const ShapeSchedule s(
        BodyFamily::appendage(Sweep::rod_pair, {5, 4, 2}, 2, 2.7, 0, SpinHold::omega, {1, 0, 0}),
        {{24, 32, 0, 1, Ramp::smoothstep}});
    const Vec3 w0{0.3, 1, 0.55};
    const std::vector<double> t = grid(100, 20000);
    const ModulatedTrajectory r = rk4_modulated_body(s, w0, t, 2e-3);
    const std::vector<double> f = flip_times(r.t, r.moments, r.omega, std::sqrt(0.5));
    const double T0 = TorqueFreeBody(s.moments(0), w0).T();
    REQUIRE(f.size() >= 2);
    for (std::size_t i = 0; i + 1 < f.size(); ++i)
        CHECK(f[i + 1] - f[i] == Approx(T0 / 2).epsilon(1e-5));
    CHECK(f.back() < 24);
    int changes_after = 0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
        changes_after += t[i] > 32 && (r.omega[i][1] < 0) != (r.omega[i + 1][1] < 0);
    CHECK(changes_after >= 6);
    CHECK(flip_amplitude(r.moments.back(), r.omega.back()) < std::sqrt(0.5));
    CHECK(instant_taxonomy(r.moments.front(), r.omega.front(), 1e-12).dc_axis == 3);
    CHECK(instant_taxonomy(r.moments.back(), r.omega.back(), 1e-12).dc_axis == 1);
}
