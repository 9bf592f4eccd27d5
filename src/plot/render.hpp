// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Rendering figures and documents to bytes (writing them is io's, docs/design.md §1).
//
//   std::string png = plot::render_png_bytes(fig);          // fig.dpi, libdeflate level 3 (png.hpp)
//   std::string pdf = plot::render_pdf_bytes(fig);           // PdfMetadata{} dates fixed
//   std::string doc = plot::render_pdf_bytes(pages, meta);   // several pages
//
// PNG: figure points are scaled by dpi/72; the size is round(width_in·dpi) ×
// round(height_in·dpi) pixels. PDF: vector output, 1 pt = 1 PDF unit, fonts embedded as
// subsets, ImageSource artists made at fig.print_dpi (in a PNG at fig.dpi, 1:1). Both are
// byte-identical from run to run (the PDF dates come from the metadata, never the clock)
// when the image sources are. For benchmarks, render_raster and encode_png time the
// drawing and the encoding apart.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "plot/figure.hpp"
#include "plot/png.hpp"
#include "plot/raster.hpp"
#include "plot/text_page.hpp"

namespace quartic::plot {

struct PdfMetadata {
    std::string title;
    std::string author;
    std::string subject;
    std::string keywords;
    std::string creator = "quartic-report";
    // Creation and modification date, "YYYY-MM-DDThh:mm:ss" with an optional
    // "Z" or "+hh:mm"; fixed so that output does not change between runs.
    std::string date = "2000-01-01T00:00:00Z";
};

// Draws the figure at fig.dpi into a new ARGB32 raster.
Raster render_raster(const Figure& fig);
// Draws it into kept storage (the storage render_png_bytes draws into, which any thread
// takes again) and hands that to use, which may overwrite it; the storage is kept for the
// next drawing, so that drawing frame after frame meets no new raster's page faults.
void draw_in_kept_raster(const Figure& fig, const std::function<void(Raster&)>& use);

std::string render_png_bytes(const Figure& fig, const PngOptions& options = {});
std::string render_pdf_bytes(const Figure& fig, const PdfMetadata& meta = {});
// SVG 1.1 in points, text as glyph outlines (Cairo's <symbol>s), ImageSource artists
// embedded as PNG at fig.print_dpi; `metadata`, when given, as the text of a <metadata>
// element first in the document.
std::string render_svg_bytes(const Figure& fig, std::string_view metadata = {});
std::string render_pdf_bytes(const std::vector<Page>& pages, const PdfMetadata& meta = {});

}  // namespace quartic::plot
