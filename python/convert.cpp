// SPDX-License-Identifier: BSD-3-Clause
#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>

#include <fmt/format.h>

#include "util/overloaded.hpp"

namespace quartic::python {

namespace {

// A float64 array of `shape` + `item` holding `values`; a numpy float64 scalar for a
// scalar t and no item shape.
py::object array_of(const double* values, const Shape& shape, std::size_t count,
                    std::vector<py::ssize_t> item = {}) {
    std::vector<py::ssize_t> dims = shape.value_or(std::vector{py::ssize_t(count)});
    dims.insert(dims.end(), item.begin(), item.end());
    py::array_t<double> out(dims);
    std::copy_n(values, out.size(), out.mutable_data());
    if (out.ndim() == 0) return out[py::tuple()];  // numpy.float64
    return out;
}

// The same from a vector the array takes over, without a copy.
py::object array_of(std::vector<double>&& values, const Shape& shape) {
    const std::vector<py::ssize_t> dims = shape.value_or(std::vector{py::ssize_t(values.size())});
    auto owner = std::make_unique<std::vector<double>>(std::move(values));
    const double* data = owner->data();
    const py::capsule free(owner.get(),
                           [](void* p) { delete static_cast<std::vector<double>*>(p); });
    owner.release();  // the capsule's now
    py::array_t<double> out(dims, data, free);
    if (out.ndim() == 0) return out[py::tuple()];
    return out;
}

}  // namespace

namespace {

const char* type_name(const py::handle& value) { return Py_TYPE(value.ptr())->tp_name; }

[[noreturn]] void wrong_type(const char* keyword, const char* expected, const py::handle& value) {
    throw py::type_error(
        fmt::format("{}: expected {}, got {}", keyword, expected, type_name(value)));
}

// False for a numpy scalar or array whose dtype is not int, unsigned or float (bool,
// complex, str, object): not real numbers. True for anything without a dtype.
bool real_dtype(const py::handle& value) {
    if (!py::hasattr(value, "dtype")) return true;
    const char kind = value.attr("dtype").attr("kind").cast<char>();
    return kind == 'f' || kind == 'i' || kind == 'u';
}

bool text(const py::handle& value) {
    return py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value);
}

// The numbers of a sequence, an array or a scalar as a C-ordered float64 array.
py::array_t<double> real_array(const char* keyword, const py::handle& value) {
    constexpr const char* expected = "real numbers";
    if (text(value) || PyBool_Check(value.ptr())) wrong_type(keyword, expected, value);
    const py::array any = py::array::ensure(value);
    if (!any || !real_dtype(any))
        throw py::type_error(
            fmt::format("{}: expected {}, got {}{}", keyword, expected, type_name(value),
                        any ? " of dtype " + any.dtype().attr("name").cast<std::string>() : ""));
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(any);
}

}  // namespace

api::Param<double> real(const char* keyword, const py::handle& value) {
    api::Param<double> p{keyword};
    if (value.is_none()) return p;
    constexpr const char* expected = "a real number (float or int)";
    const bool array = py::hasattr(value, "ndim") && value.attr("ndim").cast<int>() != 0;
    if (text(value) || PyBool_Check(value.ptr()) || array || !real_dtype(value) ||
        !PyNumber_Check(value.ptr()))
        wrong_type(keyword, expected, value);
    const double x = PyFloat_AsDouble(value.ptr());  // __float__, or __index__ for an int
    if (x == -1 && PyErr_Occurred()) {
        if (!PyErr_ExceptionMatches(PyExc_OverflowError)) {
            PyErr_Clear();
            wrong_type(keyword, expected, value);
        }
        PyErr_Clear();
        throw py::value_error(fmt::format(
            "{}: expected a finite number, got an int out of the range of a double", keyword));
    }
    p.value = x;
    return p;
}

api::Param<long long> integer(const char* keyword, const py::handle& value) {
    api::Param<long long> p{keyword};
    if (value.is_none()) return p;
    if (PyBool_Check(value.ptr()) || !real_dtype(value) || !PyIndex_Check(value.ptr()))
        wrong_type(keyword, "an int", value);
    const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!index) throw py::error_already_set();
    int overflow = 0;
    p.value = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow != 0)
        throw py::value_error(fmt::format("{}: expected an integer of at most 64 bits", keyword));
    return p;
}

api::Param<std::vector<double>> reals(const char* keyword, const py::handle& value) {
    api::Param<std::vector<double>> p{keyword};
    if (value.is_none()) return p;
    if (PyNumber_Check(value.ptr()) && !py::hasattr(value, "__len__"))
        wrong_type(keyword, "a sequence of real numbers", value);
    const py::array_t<double> a = real_array(keyword, value);
    if (a.ndim() != 1)
        throw py::value_error(
            fmt::format("{}: expected a sequence of numbers, got an array of {} "
                        "dimensions",
                        keyword, a.ndim()));
    p.value.emplace(a.data(), a.data() + a.size());
    return p;
}

bool flag(const char* keyword, const py::handle& value) {
    const bool numpy_bool = py::hasattr(value, "dtype") && py::hasattr(value, "ndim") &&
                            value.attr("ndim").cast<int>() == 0 &&
                            value.attr("dtype").attr("kind").cast<char>() == 'b';
    if (!PyBool_Check(value.ptr()) && !numpy_bool) wrong_type(keyword, "a bool", value);
    return PyObject_IsTrue(value.ptr()) == 1;
}

Shape read_times(api::Param<std::vector<double>>& t, const py::handle& value) {
    t = {"t"};
    if (value.is_none()) return std::nullopt;
    const py::array_t<double> a = real_array("t", value);
    t.value.emplace(a.data(), a.data() + a.size());
    return std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim());
}

api::Param<std::filesystem::path> path(const char* keyword, const py::handle& value) {
    api::Param<std::filesystem::path> p{keyword};
    if (value.is_none()) return p;
    py::object name;
    try {
        name = py::module_::import("os").attr("fspath")(value);
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_TypeError)) throw;
        wrong_type(keyword, "a path (str, bytes or os.PathLike)", value);
    }
    std::string text = name.cast<std::string>();  // a str or bytes
    if (text.find('\0') != std::string::npos)     // the system would read it cut short
        throw py::value_error(fmt::format("{}: expected a path without a NUL byte, got {}", keyword,
                                          py::repr(name).cast<std::string>()));
    p.value = std::move(text);
    return p;
}

api::Param<std::vector<std::string>> names(const char* keyword, const py::handle& value) {
    api::Param<std::vector<std::string>> p{keyword};
    if (value.is_none()) return p;
    constexpr const char* expected = "a str or a sequence of str";
    if (py::isinstance<py::str>(value)) {
        p.value = {value.cast<std::string>()};
        return p;
    }
    if (!py::isinstance<py::sequence>(value)) wrong_type(keyword, expected, value);
    p.value.emplace();
    for (const py::handle item : value) {
        if (!py::isinstance<py::str>(item))
            throw py::type_error(fmt::format("{}: expected {}, got {} holding {}", keyword,
                                             expected, type_name(value), type_name(item)));
        p.value->push_back(item.cast<std::string>());
    }
    return p;
}

py::object to_python(const report::Json& doc) {
    return std::visit(util::overloaded{
                          // A number that does not apply (docs/design.md §3).
                          [](std::nullptr_t) -> py::object { return py::float_(NAN); },
                          [](bool b) -> py::object { return py::bool_(b); },
                          [](std::int64_t i) -> py::object { return py::int_(i); },
                          [](double d) -> py::object { return py::float_(d); },
                          [](const std::string& s) -> py::object { return py::str(s); },
                          [](const report::Json::Array& items) -> py::object {
                              py::list out;
                              for (const auto& item : items) out.append(to_python(item));
                              return out;
                          },
                          [](const report::Json::Object& members) -> py::object {
                              py::dict out;
                              for (const auto& [key, value] : members)
                                  out[py::str(key)] = to_python(value);
                              return out;
                          },
                      },
                      doc.variant());
}

py::dict to_python(api::Solution&& s, const Shape& shape) {
    py::dict out;
    out["t"] = array_of(std::move(s.t), shape);
    out["q_spectral"] = array_of(std::move(s.q_spectral), shape);
    out["q_rk4"] = array_of(std::move(s.q_rk4), shape);
    out["dt"] = s.dt;
    out["energy_drift"] = s.energy_drift;
    out["extent"] = s.extent;
    out["left_forward"] = s.left_forward;
    out["left_backward"] = s.left_backward;
    return out;
}

py::dict to_python(api::PendulumSamples&& s, const Shape& shape) {
    py::dict out;
    out["t"] = array_of(std::move(s.t), shape);
    out["theta"] = array_of(std::move(s.theta), shape);
    out["dtheta"] = array_of(std::move(s.dtheta), shape);
    out["theta_rk4"] = array_of(std::move(s.theta_rk4), shape);
    out["dtheta_rk4"] = array_of(std::move(s.dtheta_rk4), shape);
    out["dt"] = s.dt;
    out["energy_drift"] = s.energy_drift;
    return out;
}

// Vectors as n × 3 and matrices as n × 3 × 3 doubles, laid out as C arrays.
static_assert(sizeof(core::Vec3) == 3 * sizeof(double));
static_assert(sizeof(core::Matrix3) == 9 * sizeof(double));
namespace {
template <class T>
const double* doubles(const std::vector<T>& items) {
    return reinterpret_cast<const double*>(items.data());
}
}  // namespace

py::dict to_python(const api::BodyRates& r, const Shape& shape) {
    const std::size_t n = r.t.size();
    py::dict out;
    out["t"] = array_of(r.t.data(), shape, n);
    out["w_spectral"] = array_of(doubles(r.spectral), shape, n, {3});
    out["w_rk4"] = array_of(doubles(r.rk4), shape, n, {3});
    out["dt"] = r.dt;
    out["energy_drift"] = r.energy_drift;
    out["L2_drift"] = r.momentum_drift;
    return out;
}

py::dict to_python(const api::AttitudeSamples& a, const Shape& shape) {
    const std::size_t n = a.t.size();
    std::vector<double> q;  // scalar last, as scipy.spatial.transform.Rotation
    q.reserve(4 * n);
    for (const auto& x : a.quaternion) q.insert(q.end(), {x.x, x.y, x.z, x.w});
    py::dict out;
    out["t"] = array_of(a.t.data(), shape, n);
    out["quaternion"] = array_of(q.data(), shape, n, {4});
    out["rotation"] = array_of(doubles(a.rotation), shape, n, {3, 3});
    out["omega"] = array_of(doubles(a.omega), shape, n, {3});
    return out;
}

}  // namespace quartic::python
