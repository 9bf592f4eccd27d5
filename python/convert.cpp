#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>

namespace quartic::python {

namespace {

template <class... F>
struct overloaded : F... {
    using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

// A float64 array of `shape` holding `values`.
py::array_t<double> array_of(const double* values, std::vector<py::ssize_t> shape) {
    py::array_t<double> out(shape);
    std::copy_n(values, out.size(), out.mutable_data());
    return out;
}

py::object time_or_none(double t) { return std::isnan(t) ? py::none() : py::object(py::float_(t)); }

}  // namespace

void set_text(api::Arg& arg, const py::handle& value) {
    if (!value.is_none()) arg.text = py::str(value).cast<std::string>();
}

void set_list_text(api::Arg& arg, const py::handle& value) {
    if (value.is_none() || py::isinstance<py::str>(value)) return set_text(arg, value);
    if (!py::isinstance<py::iterable>(value)) return set_text(arg, value);
    std::string text;
    for (const py::handle item : value) {
        if (!text.empty()) text += ',';
        text += py::str(item).cast<std::string>();
    }
    arg.text = text;
}

void set_path_text(api::Arg& arg, const py::handle& value, const char* keyword) {
    if (value.is_none()) return;
    const py::object path = py::module_::import("os").attr("fspath")(value);
    std::string text = path.cast<std::string>();
    if (text.find('\0') != std::string::npos)
        throw py::value_error(std::string(keyword) + ": expected a path without a NUL byte, got " +
                              py::repr(path).cast<std::string>());
    arg.text = std::move(text);
}

std::vector<py::ssize_t> set_times(api::TimeArgs& times, const py::handle& t) {
    if (t.is_none() || py::isinstance<py::str>(t)) {
        set_text(times.t, t);
        return {};  // the shape of the times read from the text: 1-D
    }
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(t);
    if (!a) throw py::type_error("t: expected an array of times (or their text)");
    times.t_values.emplace(a.data(), a.data() + a.size());
    return {a.shape(), a.shape() + a.ndim()};
}

py::object to_python(const report::Json& doc) {
    return std::visit(overloaded{
                          [](std::nullptr_t) -> py::object { return py::none(); },
                          [](bool b) -> py::object { return py::bool_(b); },
                          [](std::int64_t i) -> py::object { return py::int_(i); },
                          // As the JSON writer: a non-finite number is null.
                          [](double d) -> py::object {
                              return std::isfinite(d) ? py::object(py::float_(d)) : py::none();
                          },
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

py::dict to_python(const api::Solution& s, const std::vector<py::ssize_t>& shape) {
    const std::vector<py::ssize_t> dims =
        shape.empty() ? std::vector<py::ssize_t>{py::ssize_t(s.t.size())} : shape;
    py::dict out;
    out["t"] = array_of(s.t.data(), dims);
    out["q_spectral"] = array_of(s.q_spectral.data(), dims);
    out["q_rk4"] = array_of(s.q_rk4.data(), dims);
    out["dt"] = s.dt;
    out["energy_drift"] = s.energy_drift;
    out["extent"] = s.extent;
    out["left_forward"] = time_or_none(s.left_forward);
    out["left_backward"] = time_or_none(s.left_backward);
    return out;
}

py::dict to_python(const api::BodyRates& r, const std::vector<py::ssize_t>& shape) {
    std::vector<py::ssize_t> dims =
        shape.empty() ? std::vector<py::ssize_t>{py::ssize_t(r.t.size())} : shape;
    py::dict out;
    out["t"] = array_of(r.t.data(), dims);
    dims.push_back(3);
    static_assert(sizeof(core::Vec3) == 3 * sizeof(double));  // a vector of them: n × 3
    out["w_spectral"] = array_of(reinterpret_cast<const double*>(r.spectral.data()), dims);
    out["w_rk4"] = array_of(reinterpret_cast<const double*>(r.rk4.data()), dims);
    out["dt"] = r.dt;
    out["energy_drift"] = r.energy_drift;
    out["L2_drift"] = r.momentum_drift;
    return out;
}

}  // namespace quartic::python
