// SPDX-License-Identifier: BSD-3-Clause
// Renders the demo figures for looking at them: plot_demo DIR writes DIR/demo-3x3.png,
// DIR/demo-3x3.pdf, DIR/demo-12.png, DIR/demo-rows.png, DIR/demo-images.png and .pdf, and
// DIR/demo-doc.pdf (figures and a text page).
#include <cstdio>
#include <fstream>
#include <string>

#include "demo_figure.hpp"
#include "plot/render.hpp"

using namespace quartic::plot;

namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : ".";
    try {
        const Figure a = demo::grid_3x3();
        write_bytes(dir + "/demo-3x3.png", render_png_bytes(a));
        PdfMetadata meta;
        meta.title = "demo";
        write_bytes(dir + "/demo-3x3.pdf", render_pdf_bytes(a, meta));
        write_bytes(dir + "/demo-12.png", render_png_bytes(demo::grid_12()));
        write_bytes(dir + "/demo-rows.png", render_png_bytes(demo::two_rows()));
        write_bytes(dir + "/demo-images.png", render_png_bytes(demo::image_panels()));
        write_bytes(dir + "/demo-images.pdf", render_pdf_bytes(demo::image_panels(), meta));
        TextPage page;
        page.title = "Spectral parameters of the demo";
        page.footer = "quartic-report demo";
        page.blocks.push_back(Heading{"Archetype (+1, \u22121)"});
        page.blocks.push_back(
            Paragraph{"Energies below zero trap the motion in one well: "
                      "<i>k</i> &gt; 1, even cosine harmonics and a DC term "
                      "<i>c</i>₀/2 = <i>Ω</i>₀/<i>ζ</i>."});
        Table t;
        t.caption = "<i>Table 1.</i> Harmonic coefficients.";
        t.header = {"<i>n</i>", "kind", "coefficient"};
        for (int n = 1; n <= 60; ++n)
            t.rows.push_back({std::to_string(n), n % 2 ? "cos" : "sin", std::to_string(1.0 / n)});
        page.blocks.push_back(t);
        meta.title = "demo document";
        write_bytes(dir + "/demo-doc.pdf", render_pdf_bytes(std::vector<Page>{a, page}, meta));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "plot_demo: %s\n", e.what());
        return 1;
    }
    return 0;
}
