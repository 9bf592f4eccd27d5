// SPDX-License-Identifier: BSD-3-Clause
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "plot/error.hpp"
#include "plot/render.hpp"

using namespace quartic::plot;
using namespace plot_test;

namespace {

int pdf_pages(const std::string& pdf) {
    ScratchDir dir;
    write_bytes(dir.file("p.pdf"), pdf);
    const std::string info = run("pdfinfo " + dir.file("p.pdf"));
    const auto at = info.find("Pages:");
    return at == std::string::npos ? -1 : std::stoi(info.substr(at + 6));
}

TextPage table_page(int rows) {
    TextPage page;
    page.title = "Harmonics";
    page.footer = "footer";
    Table t;
    t.header = {"<i>n</i>", "coefficient"};
    for (int i = 0; i < rows; ++i) t.rows.push_back({std::to_string(i), "0.5"});
    page.blocks.push_back(t);
    return page;
}

}  // namespace

TEST_CASE("a text page flows onto as many pages as its table needs", "[text_page]") {
    // At 10 pt, a row is about 17 pt; an A4 page with 0.9 in margins holds ~38 rows.
    CHECK(pdf_pages(render_pdf_bytes(std::vector<Page>{table_page(10)})) == 1);
    CHECK(pdf_pages(render_pdf_bytes(std::vector<Page>{table_page(100)})) == 3);
    const int many = pdf_pages(render_pdf_bytes(std::vector<Page>{table_page(400)}));
    CHECK(many >= 9);
    CHECK(many <= 12);
}

TEST_CASE("a long paragraph breaks across pages line by line", "[text_page]") {
    TextPage page;
    std::string text;
    for (int i = 0; i < 600; ++i) text += "the spectral clock of the quartic oscillator ";
    page.blocks.push_back(Paragraph{text});
    CHECK(pdf_pages(render_pdf_bytes(std::vector<Page>{page})) >= 2);
}

TEST_CASE("the PDF text holds what the page said", "[text_page]") {
    ScratchDir dir;
    TextPage page;
    page.title = "Spectral parameters";
    page.blocks.push_back(Heading{"Archetype (+1, −1)"});
    page.blocks.push_back(Paragraph{"Trapped in one well: <i>k</i> &gt; 1."});
    page.blocks.push_back(Table{"Table 1", {"n", "c"}, {{"1", "0.95"}, {"3", "0.05"}}, {}});
    write_bytes(dir.file("t.pdf"), render_pdf_bytes(std::vector<Page>{page}));
    const std::string text = run("pdftotext -layout " + dir.file("t.pdf") + " -");
    CHECK_THAT(text, Catch::Contains("Spectral parameters"));
    CHECK_THAT(text, Catch::Contains("Archetype (+1, −1)"));
    CHECK_THAT(text, Catch::Contains("Trapped in one well: k > 1."));
    CHECK_THAT(text, Catch::Contains("0.95"));
}

TEST_CASE("validate(TextPage) refuses bad markup and ragged tables", "[text_page]") {
    TextPage page;
    page.blocks.push_back(Paragraph{"<b>unclosed"});
    CHECK_THROWS_WITH(validate(page), Catch::Contains("block 0"));
    TextPage ragged;
    ragged.blocks.push_back(Table{"", {"a", "b"}, {{"1", "2", "3"}}, {}});
    CHECK_THROWS_WITH(validate(ragged), Catch::Contains("3 cells for 2 columns"));
    CHECK_THROWS_AS(render_pdf_bytes(std::vector<Page>{ragged}), Error);
    TextPage tiny;
    tiny.width_in = 1;
    CHECK_THROWS_AS(validate(tiny), Error);
}
