// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The docstrings of the module `quartic` (docs/design.md §3, "The Python module"): each
// argument's type, each field's type and units. The equation's units are the user's: t in
// its time unit, q in its length unit, rates in radians per time unit.

namespace quartic::python::doc {

inline constexpr const char* module =
    R"(Exact Fourier series of the quartic oscillator and the torque-free rigid body.

The commands of quartic-report as functions: params, solve, spacecraft, attitude,
pendulum, run and figure. Keyword arguments are the command's flags (--t-end is t_end).
Numbers are floats or ints (numpy scalars too), lists of them sequences or numpy arrays;
a value of the wrong type (a str such as '-0.25', a bool) raises TypeError, a bad value
ValueError, each message starting with the keyword ("epsilon: expected a finite number, got nan").
A number that is infinite is inf, one that does not apply nan (never None).)";

inline constexpr const char* params =
    R"(The spectral parameters and harmonics of one motion (`quartic-report params`).

Arguments (keyword only): the backbone form sigma, gamma (each -1, 0 or 1) and epsilon
(its energy), or the physical form c4, c2 (U(x) = c4 x^4 + c2 x^2) and energy: floats or
ints. tol (float in (0, 1), default 1e-16): harmonics down to this size relative to the
largest.

Returns a dict: archetype {sigma: int, gamma: int}; class (int 1 or 2, nan when unbound);
regime (str); A0, A1, A2 (float, the roots of eq:spectral_scale); zeta (float);
Omega_L (float, rad per time unit); k (float, the modulus); T (float, time: the clock of
the series, inf on a separatrix); period (float, time: the motion's own period);
Omega0 = 2 pi / T (float, rad per time unit); kappa (float); tau_star (float, time: the
blow-up time of the imaginary-time image, inf for the harmonic archetype); dc (float,
length: the constant term); harmonics, a list of {n: int, kind: 'cos' or 'sin',
coefficient: float (length)}. A field that does not apply (no motion) is nan.)";

inline constexpr const char* solve =
    R"(q(t) from the exact series and from an RK4 reference (`quartic-report solve`).

Arguments (keyword only): the equation as for params, or sigma, gamma (or c4, c2) with an
initial state x0, v0 (floats); the times t (a float, a sequence or an array of any shape)
or t_end (float) and samples (int, 2 to 1000000); dt (float, the RK4 step; default one
that keeps its error near 1e-10); rk4 (bool, default True; False: the series alone).

Returns a dict: t, q_spectral, q_rk4 (float64 arrays of t's shape, numpy.float64 for a
scalar t; time and length; q_rk4 nan where the reference left the motion's region and
throughout without it); dt (float, time); energy_drift (float, max |E(t) - E(0)|);
extent (float, length: the largest |q| of the motion); left_forward, left_backward
(float, time: where the reference left the motion's region, nan when it stayed).
Without rk4, dt, energy_drift, left_forward and left_backward are nan.)";

inline constexpr const char* pendulum =
    R"(The plane pendulum theta'' + omega0^2 sin(theta) = 0 (`quartic-report pendulum`).

Arguments (keyword only): omega0 (float > 0, rad per time unit) with energy (float >= 0;
the start theta = 0, theta' >= 0) or an initial state theta0, dtheta0 (floats); tol
(float in (0, 1), default 1e-16: the lines kept); the times t, or t_end and samples, and
dt and rk4 as for solve.

Without times returns a dict: omega0, energy, regime ('rest', 'libration', 'separatrix'
or 'rotation'), k, k2, kp2, K, K_prime, T (the clock of the series: 4K/omega0 in
libration, 4Kk/omega0 in rotation), period (the motion's own: T, or T/2 in rotation),
Omega0 = 2 pi / T, decay (the exponent per line), theta_max, rate_dc (2 Omega0 in
rotation, else 0), shift (the state on the canonical motion), rate_harmonics and
angle_harmonics (lists of {n: int, kind: 'cos' or 'sin', coefficient: float}); a field
that does not apply is nan (T and period inf at the separatrix). With times: t, theta,
dtheta, theta_rk4, dtheta_rk4 (float64 arrays of t's shape), dt and energy_drift (float;
nan without rk4).)";

inline constexpr const char* spacecraft = R"(A torque-free rigid body (`quartic-report spacecraft`).

Arguments (keyword only): inertia (three positive moments, any order) and omega (the
angular velocity at t = 0, rad per time unit), each a sequence or an array of three
numbers; the times t, or t_end and samples, and dt and rk4 as for solve.

Without times returns a dict: E (float, the kinetic energy), L2 (float, |L|^2), C1, C3
(float), T (float, time: the shared period), Omega0 (float, rad per time unit), branch
(str 'C1>C3' or 'C3>C1'), axes (a list of {axis: int, class: int, regime: str, parity:
str, dc: float, harmonics}). With times: t (t's shape); w_spectral, w_rk4 (t's shape +
(3,), rad per time unit, axes in the user's order; w_rk4 nan without rk4); dt (float,
time); energy_drift, L2_drift (float, relative; nan without rk4).)";

inline constexpr const char* attitude =
    R"(The exact attitude of a torque-free rigid body at any times (`quartic-report attitude`).

Arguments (keyword only): inertia and omega as for spacecraft; the times t (a float, a
sequence or an array of any shape) or t_end (float) and samples (int).

The inertial frame has its Z axis along the angular momentum L and its X axis along the
line of nodes at t = 0, as the attitude figures draw it. Without times returns a dict: L
(float, |L|), reference_axis (int 1..3, the axis the Euler angles are measured from),
mean_precession_rate (float, rad per time unit), precession_rate_period (float, time; 0
when the rate is constant). With times: t (t's shape); quaternion (t's shape + (4,):
x, y, z, w, scalar last and w >= 0, as scipy.spatial.transform.Rotation.from_quat takes
it); rotation (t's shape + (3, 3): body to inertial, R @ (I * omega) = |L| e_Z); omega
(t's shape + (3,), the body rates, rad per time unit, axes in the user's order).)";

inline constexpr const char* run =
    R"(Runs experiment files as `quartic-report run` and returns the paths written.

path: a path (str, bytes or os.PathLike) or a list of them; outdir (path, -o; default the
current directory); formats (--format: a str or a list of str of png, pdf, svg, gif,
mp4); jobs (int, 1 to 256); paper, html (paths); no_fail (bool). Returns a list of str.
Raises quartic.ComparisonsFailed (its .files and .failures) when a comparison failed its
tolerance, unless no_fail.)";

inline constexpr const char* figure =
    R"(One experiment's still figure, made in memory: nothing is written.

source: the YAML text of an experiment (a str holding a newline) or the path of its file
(a str without one, bytes or os.PathLike). Text is named figure.yaml in the current
directory (its name in the outputs' provenance; relative style sheets are found from
there). Returns a quartic.Figure. What `run` refuses raises ValueError with the same
diagnostics (FILE:LINE:COL).)";

inline constexpr const char* figure_class = R"(A figure built from an experiment (quartic.figure).

png(), pdf(), svg(): the bytes `quartic-report run` writes for it, byte for byte;
_repr_png_() is png(), so a notebook shows it. to_numpy(): the PNG's pixels as a uint8
array of shape (height, width, 4), RGBA. data: the figure's JSON (NAME.json) as a dict,
its numbers as the module's other dicts give them (inf and nan where the file has null).
name: NAME of NAME.png; kind: the experiment's kind. Each call renders anew, with the
GIL released (any thread may call at once).)";

}  // namespace quartic::python::doc
