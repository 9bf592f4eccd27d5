// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to rk4.cpp, rigid_body.cpp, attitude.cpp, resonance.cpp and inertia_modulation.cpp (not installed, not
// included by any public header): fixed-step RK4 on the grid t = ±n·dt with an exact landing on each sample
// time (docs/design.md §2, "RK4").
//
// The trajectory runs on the grid from t = 0 in each direction; a sample at t is taken
// by one extra partial step of length |t| - n·dt from the last grid point n·dt <= |t|,
// branched off so the grid itself never moves. The value at t therefore does not
// depend on which other times were requested.
//
// Two steppers: odeint's runge_kutta4 on a double state, and CompensatedRK4, the same
// runge_kutta4 stepping the increment from the current point, which is kept as an
// unevaluated sum hi + lo (Kahan/TwoSum). Near a separatrix the plain double update
// x + increment rounds away the information that decides when the motion leaves the
// barrier; compensation lowers that floor by about three orders (measured: the
// difference from a long double RK4 at dt = 1e-4 over ten periods falls from 2.8e-8 to
// 9e-12 at 1e-4 of the barrier height in (+1,-1)) at 2/3 of the speed.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

// g++ 12 at -O2 can warn -Wmaybe-uninitialized inside odeint's runge_kutta4 with a
// std::array state (docs/design.md §2); the warning is false (odeint writes every element of
// its stage arrays before reading it). Silenced here only, around odeint.
#pragma GCC diagnostic push
#if !defined(__clang__)  // a GCC warning, unknown to clang
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint/integrate/integrate_n_steps.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "core/error.hpp"

namespace quartic::core::detail {

// Throws DomainError unless dt is a positive finite step.
inline void require_step(double dt, const char* function) {
    if (!(dt > 0) || !std::isfinite(dt))
        throw DomainError(std::string(function) +
                          ": the RK4 step must be positive and "
                          "finite, got dt = " +
                          std::to_string(dt));
}

// Indices of the samples taken in one direction (t >= 0 forward, t < 0 backward),
// ordered by |t|.
inline std::vector<std::size_t> samples_in_direction(std::span<const double> times, bool forward) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < times.size(); ++i)
        if ((times[i] >= 0) == forward) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(times[a]) < std::abs(times[b]);
    });
    return idx;
}

// The number of whole grid steps n with n·dt <= a, and the remainder a - n·dt >= 0,
// formed with one rounding (fma).
struct GridPoint {
    std::size_t steps = 0;
    double remainder = 0;
};
inline GridPoint grid_point(double a, double dt) {
    double n = std::floor(a / dt);
    double r = std::fma(-n, dt, a);
    if (r < 0) {  // a/dt rounded up onto an integer
        n -= 1;
        r = std::fma(-n, dt, a);
    }
    return {static_cast<std::size_t>(n), r};
}

template <class State>
using PlainRK4 = boost::numeric::odeint::runge_kutta4<State, double, State, double,
                                                      boost::numeric::odeint::array_algebra>;

// A state held as the unevaluated sum hi + lo.
template <class State>
struct Compensated {
    State hi{}, lo{};
};

template <class State>
State value_of(const State& s) {
    return s;
}
template <class State>
State value_of(const Compensated<State>& s) {
    State v;
    for (std::size_t j = 0; j < v.size(); ++j) v[j] = s.hi[j] + s.lo[j];
    return v;
}
template <class State>
void assign(State& s, const State& v) {
    s = v;
}
template <class State>
void assign(Compensated<State>& s, const State& v) {
    s = {v, State{}};
}

// RK4 with compensated summation of the state update, as an odeint stepper (so
// integrate_n_steps drives it like runge_kutta4).
template <class State>
class CompensatedRK4 {
public:
    using state_type = Compensated<State>;
    using deriv_type = State;
    using value_type = double;
    using time_type = double;
    using order_type = unsigned short;
    using stepper_category = boost::numeric::odeint::stepper_tag;
    static constexpr order_type order() { return 4; }

    template <class System>
    void do_step(System system, Compensated<State>& s, double t, double dt) {
        // The increment y is stepped from 0; the stages are evaluated at hi + (lo + y).
        auto deviation = [&](const State& y, State& dy, double tt) {
            State p;
            for (std::size_t j = 0; j < p.size(); ++j) p[j] = s.hi[j] + (s.lo[j] + y[j]);
            system(p, dy, tt);
        };
        State y{};
        inner_.do_step(deviation, y, t, dt);
        for (std::size_t j = 0; j < y.size(); ++j) {  // TwoSum (Knuth)
            const double inc = y[j] + s.lo[j];
            const double sum = s.hi[j] + inc;
            const double back = sum - s.hi[j];
            s.lo[j] = (s.hi[j] - (sum - back)) + (inc - back);
            s.hi[j] = sum;
        }
    }

private:
    PlainRK4<State> inner_;
};

template <class State>
bool finite_state(const State& s) {
    return std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); });
}

// The solution is not finite at t: an unbound motion that runs off to infinity, or an
// overflow.
[[noreturn]] inline void throw_not_finite(double t) {
    throw DomainError("rk4: the solution is not finite at t = " + std::to_string(t) +
                      " (an unbound motion, or beyond the range of doubles)");
}

// Throws DomainError unless every component of s is finite.
template <class State>
void require_finite(const State& s, double t) {
    if (!finite_state(s)) throw_not_finite(t);
}

// No region: sample_rk4, where only a non-finite sample ends a direction (and throws).
struct Anywhere {
    template <class State>
    bool operator()(const State&) const {
        return true;
    }
};

// Where a run confined to a region left it, per direction of time: the first time (a
// grid point or a sample) whose state was outside; NaN while it stayed inside.
struct Departures {
    double forward = std::numeric_limits<double>::quiet_NaN();
    double backward = std::numeric_limits<double>::quiet_NaN();
};

// Integrates d(state)/dt = system(state) from `start` at t = 0 with a Stepper
// (PlainRK4<State> or CompensatedRK4<State>) and calls visit(i, state at times[i]) once
// per sample, in order of |t| per direction. With a region `inside(state)` (anything but
// Anywhere) every grid state and sample is checked, and a direction stops at the first
// state outside (Anywhere: the first non-finite sample): its later samples are not
// visited and the time is returned. Throws DomainError for a non-finite time or start.
template <class Stepper, class State, class System, class Inside, class Visit>
Departures sample_rk4_within(const System& system, const State& start,
                             std::span<const double> times, double dt, const Inside& inside,
                             Visit&& visit) {
    namespace odeint = boost::numeric::odeint;
    using Held = typename Stepper::state_type;
    constexpr bool anywhere = std::is_same_v<Inside, Anywhere>;
    for (double t : times)
        if (!std::isfinite(t))
            throw DomainError("rk4: sample times must be finite, got t = " + std::to_string(t));
    require_finite(start, 0.0);
    auto rhs = [&system](const State& s, State& ds, double) { system(s, ds); };
    Departures left;
    for (bool forward : {true, false}) {
        const double h = forward ? dt : -dt;
        double& out_at = forward ? left.forward : left.backward;
        if (!inside(start)) out_at = 0;
        Stepper stepper;
        Held s;
        assign(s, start);
        std::size_t done = 0;
        for (std::size_t i : samples_in_direction(times, forward)) {
            if (!std::isnan(out_at)) break;
            const GridPoint g = grid_point(std::abs(times[i]), dt);
            if constexpr (anywhere) {
                odeint::integrate_n_steps(std::ref(stepper), rhs, s, double(done) * h, h,
                                          g.steps - done);
                done = g.steps;
            } else {
                // integrate_n_steps' loop, one step at a time (the same steps, the same bits).
                for (; done < g.steps; ++done) {
                    stepper.do_step(rhs, s, double(done) * h, h);
                    if (!inside(value_of(s))) {
                        out_at = double(done + 1) * h;
                        break;
                    }
                }
                if (!std::isnan(out_at)) break;
            }
            Held out = s;
            if (g.remainder > 0)
                stepper.do_step(rhs, out, double(done) * h, forward ? g.remainder : -g.remainder);
            const State v = value_of(out);
            if (!(anywhere ? finite_state(v) : inside(v))) {
                out_at = times[i];
                break;
            }
            visit(i, v);
        }
    }
    return left;
}

// sample_rk4_within without a region: throws DomainError for a non-finite sample.
template <class Stepper, class State, class System, class Visit>
void sample_rk4(const System& system, const State& start, std::span<const double> times, double dt,
                Visit&& visit) {
    const Departures d = sample_rk4_within<Stepper>(system, start, times, dt, Anywhere{},
                                                    std::forward<Visit>(visit));
    for (const double t : {d.forward, d.backward})
        if (!std::isnan(t)) throw_not_finite(t);
}

}  // namespace quartic::core::detail

#pragma GCC diagnostic pop
