// SPDX-License-Identifier: BSD-3-Clause
#include "figure.hpp"

#include <string>
#include <utility>

#include <pybind11/numpy.h>

#include "api/figure.hpp"
#include "convert.hpp"
#include "docstrings.hpp"

namespace quartic::python {

namespace {

// YAML text (a str holding a newline), else the path of a file.
api::FigureSource source_of(const py::handle& source) {
    if (py::isinstance<py::str>(source)) {
        std::string text = source.cast<std::string>();
        if (text.find('\n') != std::string::npos) return {"figure.yaml", std::move(text)};
    }
    return {*path("source", source), std::nullopt};
}

// f's bytes from `render`, made with the GIL released.
template <class Render>
py::bytes rendered(const api::Figure& f, Render render) {
    std::string bytes;
    {
        py::gil_scoped_release computing;
        bytes = (f.*render)();
    }
    return py::bytes(bytes);
}

py::array_t<std::uint8_t> to_numpy(const api::Figure& f) {
    api::Rgba image;
    {
        py::gil_scoped_release computing;
        image = f.rgba();
    }
    py::array_t<std::uint8_t> out(
        {py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)});
    std::copy(image.pixels.begin(), image.pixels.end(), out.mutable_data());
    return out;
}

// NAME.json as the module's other dicts are made (to_python: null is nan, never None).
py::object data(const api::Figure& f) {
    report::Json doc;
    {
        py::gil_scoped_release computing;
        doc = f.document();
    }
    return to_python(doc);
}

api::Figure figure(const py::object& source) {
    const api::FigureSource s = source_of(source);
    py::gil_scoped_release computing;
    return api::figure(s);
}

}  // namespace

void bind_figure(py::module_& m) {
    py::class_<api::Figure>(m, "Figure", doc::figure_class)
        .def("png", [](const api::Figure& f) { return rendered(f, &api::Figure::png); })
        .def("_repr_png_", [](const api::Figure& f) { return rendered(f, &api::Figure::png); })
        .def("pdf", [](const api::Figure& f) { return rendered(f, &api::Figure::pdf); })
        .def("svg", [](const api::Figure& f) { return rendered(f, &api::Figure::svg); })
        .def("to_numpy", &to_numpy)
        .def_property_readonly("data", &data)
        .def_property_readonly("name", &api::Figure::name)
        .def_property_readonly("kind", &api::Figure::kind)
        .def("__repr__", [](const api::Figure& f) {
            return "<quartic.Figure " + f.name() + " (" + f.kind() + ")>";
        });
    m.def("figure", &figure, pybind11::arg("source"), doc::figure);
}

}  // namespace quartic::python
