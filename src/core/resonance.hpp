// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Structural resonance driven by a tumbling body (sec:spacecraft, "Parity selection
// gives engineering leverage", A; docs/design.md §2, "Structural resonance"). A mode is a
// damped linear oscillator η'' + 2ζω_s η' + ω_s² η = g(t) driven by the body through one of
// three loads: the rate ω_a (the paper's statement), the Euler-force load dω_a/dt, or
// the centrifugal load ω_a ω_b. Every load is a Fourier series on the body's clock Ω0,
// so the steady state is exact, harmonic by harmonic, through
// H(Ω) = 1/(ω_s² − Ω² + 2iζω_sΩ); an RK4 of Euler's equations together with the mode,
// started at rest and run until its transient has decayed, is the reference.
//
//   const BodySpectrum body = body_series({8, 5, 3}, omega0, 1e-16);
//   const FourierCoefficients g = drive_series(body, {Drive::centrifugal, {3, 3}}, 1e-16);
//   const SteadyState eta = steady_state(g, {2 * Omega0, 0.01});
//   eta.rms();           // sqrt(η_0² + ½ Σ |a_n − i b_n|² |H(nΩ0)|²)
//   eta.value(t - body.epoch);
#include <array>
#include <complex>
#include <string_view>
#include <vector>

#include <quartic/core/body_spectrum.hpp>
#include <quartic/core/rigid_body.hpp>
#include <quartic/core/spectrum_fit.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

// "rate", "acceleration", "centrifugal": the names of the YAML and the JSON.
enum class Drive { rate, acceleration, centrifugal };
inline constexpr std::array<Drive, 3> all_drives{Drive::rate, Drive::acceleration,
                                                 Drive::centrifugal};
QUARTIC_API std::string_view to_string(Drive d);

// The body axes a load reads: 2 for the centrifugal ω_a ω_b, else 1.
inline int axis_count(Drive d) { return d == Drive::centrifugal ? 2 : 1; }

// A load on the mode: the drive and the body axes (user order, 1..3) it reads; rate and
// acceleration read axes[0] only, centrifugal ω_a ω_b with a = axes[0], b = axes[1]
// (a = b allowed: ω_a²).
struct Load {
    Drive drive = Drive::rate;
    std::array<int, 2> axes{1, 1};
};

// The mode: natural frequency ω_s > 0 and damping ratio 0 < ζ < 1.
struct Mode {
    double omega_s = 1;
    double zeta = 0.01;
};

// The body's own series (analytic_spectrum) at every harmonic the rigid body keeps above
// tol of each axis's amplitude (TorqueFreeBody's truncation): the epoch, the period and
// per axis dc, a_n, b_n in units of ω. Throws DomainError for a motion without a period.
QUARTIC_API BodySpectrum body_series(const Vec3& inertia, const Vec3& omega0, double tol);

// The series differentiated term by term: (a_n, b_n) → (nΩ0 b_n, −nΩ0 a_n), dc → 0.
QUARTIC_API FourierCoefficients derivative(const FourierCoefficients& g);

// The product of two series on one clock, by the exact convolution of their
// coefficients (cos·cos, sin·sin and cos·sin to the sum and difference harmonics), up to
// n_max(a) + n_max(b); the top harmonics below tol of the product's largest term are
// dropped. Throws DomainError for series of different periods.
QUARTIC_API FourierCoefficients product(const FourierCoefficients& a, const FourierCoefficients& b,
                                        double tol);

// The load's series g(τ), τ = t − epoch: ω_a, its term-by-term derivative, or the
// product ω_a ω_b truncated by tol. Throws DomainError for an axis outside 1..3.
QUARTIC_API FourierCoefficients drive_series(const BodySpectrum& body, const Load& load,
                                             double tol);

// H(Ω) = 1/(ω_s² − Ω² + 2iζω_sΩ), with ω_s² − Ω² formed as (ω_s − Ω)(ω_s + Ω).
QUARTIC_API std::complex<double> mode_response(double Omega, const Mode& mode);

// The steady state η(τ) = η_0 + Σ Re[Z_n e^{inΩ0τ}], η_0 = a_0/ω_s², Z_n = (a_n − i b_n)
// H(nΩ0): the periodic solution of the mode under g, τ = t − epoch.
struct SteadyState {
    double period = 0;
    double dc = 0;
    std::vector<std::complex<double>> Z;  // index n; Z[0] unused (0)
    double value(double tau) const;
    double rate(double tau) const;  // dη/dτ
    // sqrt(η_0² + ½ Σ |Z_n|²): the RMS over one period (Parseval).
    double rms() const;
};
QUARTIC_API SteadyState steady_state(const FourierCoefficients& g, const Mode& mode);
// steady_state(g, mode).rms() without building the state.
QUARTIC_API double steady_rms(const FourierCoefficients& g, const Mode& mode);

// How long the RK4 reference runs: from rest at t = 0 the free transient, of amplitude
// A = |(x0, (v0 + ζω_s x0)/ω_d)| with (x0, v0) = −(η, η') of the steady state at t = 0,
// decays like A e^{−ζω_s t}; the run lasts whole periods until it is below tol/10 of the
// steady RMS, and one period more, over which the RMS is taken. The step is T/steps_per_
// period, at most the rigid body's default step (relaxed from its 1e-10 to tol/10 as
// h ∝ error^¼) and (12 ζ tol)^¼ / ω_s (RK4's relative error on an oscillator grows like
// (hω)⁴/120 and near resonance 1/ζ amplifies it).
struct ReferencePlan {
    long steps_per_period = 0;
    long periods = 0;  // the last one is the one measured
    double dt = 0;
    double steps() const { return double(steps_per_period) * double(periods); }
};
QUARTIC_API ReferencePlan reference_plan(const Vec3& inertia, const Vec3& omega0, double epoch,
                                         const SteadyState& eta, const Mode& mode, double tol);

// The RK4 reference: Euler's equations I ω' = (Iω) × ω from ω(0) = omega0 together with
// the mode from η = η' = 0, the load formed from the integrated ω (acceleration: Euler's
// right-hand side), compensated RK4 (rk4_grid.hpp) on the plan's grid. Over the last
// period: η at every step (t, from t_end − T to t_end − dt) and the RMS of those steps
// (the periodic trapezoid rule, exact for trigonometric polynomials below half the
// steps).
struct ResonanceRK4 {
    std::vector<double> t, eta;
    double rms = 0;
    double energy_drift = 0;  // |E(t_end) − E(0)| / E(0) of the body
};
QUARTIC_API ResonanceRK4 rk4_resonance(const Vec3& inertia, const Vec3& omega0, const Load& load,
                                       const Mode& mode, const ReferencePlan& plan);

}  // namespace quartic::core
