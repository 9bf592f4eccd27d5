// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Owning handles for Cairo objects, so that an exception (bad markup, a bad figure)
// half-way through a document leaks nothing.
#include <cairo.h>

#include <memory>

namespace quartic::plot::detail {

struct CairoRelease {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using ContextPtr = std::unique_ptr<cairo_t, CairoRelease>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoRelease>;

}  // namespace quartic::plot::detail
