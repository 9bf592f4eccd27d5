// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pages of text for multi-page PDF reports: a title, headings, paragraphs and tables,
// flowing onto as many PDF pages as they need (tables repeat their header on each).
//
//   plot::TextPage page;
//   page.title = "Spectral parameters";
//   page.blocks.push_back(plot::Paragraph{"Archetype (+1, −1), <i>ε</i> = −0.25."});
//   page.blocks.push_back(plot::Table{"", {"n", "c" + plot::sub("n")}, {{"1", "0.95"}}});
//   std::vector<plot::Page> doc{fig1, page};
//   plot::PdfMetadata meta;
//   meta.title = "quartic-report";
//   std::string pdf = plot::render_pdf_bytes(doc, meta);
#include <string>
#include <variant>
#include <vector>

#include "plot/figure.hpp"
#include "plot/style.hpp"

namespace quartic::plot {

struct Heading {
    std::string markup;
};

struct Paragraph {
    std::string markup;
    bool monospace = false;  // DejaVu Sans Mono, e.g. for command lines or JSON
};

enum class ColumnAlign { left, center, right };

// Cells are markup. Columns take their natural width; when the table is wider than the
// text, columns shrink in proportion and their cells wrap.
struct Table {
    std::string caption;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<ColumnAlign> align;  // per column; missing: left for the first, right for the rest
};

using Block = std::variant<Heading, Paragraph, Table>;

struct TextPage {
    double width_in = 8.27;  // A4
    double height_in = 11.69;
    double margin_in = 0.9;
    std::string title;
    std::vector<Block> blocks;
    std::string footer;  // markup, centred at the foot of every page it fills
    Style style;         // fonts and colours; body text is style.font.label
};

// One entry of a multi-page PDF: a figure (one page of its own size) or a text page
// (one or more pages).
using Page = std::variant<Figure, TextPage>;

// Throws Error for invalid markup or a row with more cells than the header (or than the
// first row when there is no header).
void validate(const TextPage& page);

}  // namespace quartic::plot
