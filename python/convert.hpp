// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Between Python values and the command layer (api/): keyword arguments are cast to the
// api's typed arguments, each named by its keyword (docs/design.md §3, "The Python
// module"); results become dicts and numpy arrays. None is an argument not given. A value
// of the wrong type raises TypeError naming the keyword; the api refuses bad values
// (ValueError, its message starting with the keyword).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "api/attitude.hpp"
#include "api/pendulum.hpp"
#include "api/commands.hpp"
#include "report/json.hpp"

namespace quartic::python {

namespace py = pybind11;

// A real number: a float, an int, a numpy scalar of a real dtype, anything with __float__
// (not a bool, str or bytes).
api::Param<double> real(const char* keyword, const py::handle& value);

// An integer: an int or a numpy integer (not a bool or a float).
api::Param<long long> integer(const char* keyword, const py::handle& value);

// Real numbers in a sequence or a 1-D array (--inertia, --omega).
api::Param<std::vector<double>> reals(const char* keyword, const py::handle& value);

// A flag: a bool or a numpy bool (not an int).
bool flag(const char* keyword, const py::handle& value);

// The shape the results take: that of t (empty for a scalar t: scalars), or nullopt for
// the 1-D times of t_end and samples.
using Shape = std::optional<std::vector<py::ssize_t>>;

// The times t: a real number, a sequence or an array of any shape, read in C order.
Shape read_times(api::Param<std::vector<double>>& t, const py::handle& value);

// A path: str, bytes or os.PathLike (os.fspath); one with a NUL byte raises ValueError
// naming the keyword.
api::Param<std::filesystem::path> path(const char* keyword, const py::handle& value);

// Names: a str (one) or a sequence of str.
api::Param<std::vector<std::string>> names(const char* keyword, const py::handle& value);

// bool, int, float, str, list or dict, keys in their order; a number is a float as it is
// (inf, nan), and null, a number that does not apply (the JSON writer's null), is nan.
py::object to_python(const report::Json& doc);

// The solution as {t, q_spectral, q_rk4 (NaN past where the reference left), dt,
// energy_drift, extent, left_forward, left_backward (NaN when it stayed)}; the arrays
// of t's shape.
py::dict to_python(api::Solution&& s, const Shape& shape);  // its arrays taken over

// The rates as {t, w_spectral, w_rk4 (t's shape + (3,), axes in the user's order), dt,
// energy_drift, L2_drift}.
py::dict to_python(const api::BodyRates& r, const Shape& shape);

// The attitude as {t, quaternion (t's shape + (4,), x, y, z, w), rotation (+ (3, 3)),
// omega (+ (3,))}.
py::dict to_python(const api::AttitudeSamples& a, const Shape& shape);
// The pendulum's samples: t, theta, dtheta, theta_rk4, dtheta_rk4 of t's shape, dt, energy_drift.
py::dict to_python(api::PendulumSamples&& s, const Shape& shape);

}  // namespace quartic::python
