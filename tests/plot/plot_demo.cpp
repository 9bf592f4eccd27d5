// Renders the demo figures for looking at them: plot_demo DIR writes DIR/demo-3x3.png,
// DIR/demo-3x3.pdf, DIR/demo-12.png, DIR/demo-rows.png, DIR/demo-images.png and .pdf, and
// DIR/demo-doc.pdf (figures and a text page).
#include <cstdio>
#include <string>

#include "demo_figure.hpp"
#include "plot/render.hpp"

using namespace quartic::plot;

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : ".";
    try {
        const Figure a = demo::grid_3x3();
        write_png(dir + "/demo-3x3.png", a);
        PdfMetadata meta;
        meta.title = "demo";
        write_pdf(dir + "/demo-3x3.pdf", a, meta);
        write_png(dir + "/demo-12.png", demo::grid_12());
        write_png(dir + "/demo-rows.png", demo::two_rows());
        write_png(dir + "/demo-images.png", demo::image_panels());
        write_pdf(dir + "/demo-images.pdf", demo::image_panels(), meta);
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
        write_pdf(dir + "/demo-doc.pdf", std::vector<Page>{a, page}, meta);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "plot_demo: %s\n", e.what());
        return 1;
    }
    return 0;
}
