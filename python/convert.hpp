#pragma once
// Between Python values and the command layer (api/): keyword arguments become the text
// of the flags they mirror, results become dicts and numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "api/commands.hpp"
#include "report/json.hpp"

namespace quartic::python {

namespace py = pybind11;

// arg.text = str(value) (a float's str() round-trips: the same double as the CLI's text),
// or nothing for None.
void set_text(api::Arg& arg, const py::handle& value);

// A list flag (--inertia, --omega): a str as it is, else the items' str() joined by ','.
void set_list_text(api::Arg& arg, const py::handle& value);

// A path flag (-o, --paper, --html): os.fspath(value), or nothing for None; a path with a
// NUL byte raises ValueError naming the keyword (the system would read it cut short).
void set_path_text(api::Arg& arg, const py::handle& value, const char* keyword);

// The times: a str is --t's text, anything else an array of float64 (any shape, read in
// C order) into t_values; returns the shape the results take (1-D for t_end/samples).
std::vector<py::ssize_t> set_times(api::TimeArgs& times, const py::handle& t);

// None, bool, int, float, str, list or dict, keys in their order; a non-finite number is
// None, as the JSON writer's null.
py::object to_python(const report::Json& doc);

// The solution as {t, q_spectral, q_rk4 (NaN past where the reference left), dt,
// energy_drift, extent, left_forward, left_backward (None when it stayed)}; the arrays
// of t's shape.
py::dict to_python(const api::Solution& s, const std::vector<py::ssize_t>& shape);

// The rates as {t, w_spectral, w_rk4 (t's shape + (3,), axes in the user's order), dt,
// energy_drift, L2_drift}.
py::dict to_python(const api::BodyRates& r, const std::vector<py::ssize_t>& shape);

}  // namespace quartic::python
