// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drawing a TextPage onto a PDF surface (one or more pages, each ended with show_page).
#include <cairo.h>

#include "plot/detail/text.hpp"
#include "plot/text_page.hpp"

namespace quartic::plot::detail {

// Returns the number of PDF pages drawn.
int draw_text_page(cairo_t* cr, cairo_surface_t* pdf, const TextPage& page, TextEngine& text);

}  // namespace quartic::plot::detail
