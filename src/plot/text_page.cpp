// SPDX-License-Identifier: BSD-3-Clause
#include "plot/text_page.hpp"

#include <fmt/format.h>

#include "util/overloaded.hpp"
#include "plot/detail/text.hpp"
#include "plot/detail/text_page.hpp"
#include "plot/error.hpp"
#include "plot/markup.hpp"

namespace quartic::plot {

namespace {

void check(std::string_view where, const std::string& markup) {
    if (auto err = markup_error(markup))
        throw Error(fmt::format("plot::validate(TextPage): {}: invalid markup \"{}\": {}", where,
                                markup, *err));
}

std::size_t column_count(const Table& t) {
    return t.header.empty() ? (t.rows.empty() ? 0 : t.rows.front().size()) : t.header.size();
}

}  // namespace

void validate(const TextPage& page) {
    if (!(page.width_in > 2 * page.margin_in) || !(page.height_in > 2 * page.margin_in) ||
        page.margin_in < 0)
        throw Error(
            fmt::format("plot::validate(TextPage): unusable page {} x {} in with margin {} in",
                        page.width_in, page.height_in, page.margin_in));
    check("title", page.title);
    check("footer", page.footer);
    for (std::size_t b = 0; b < page.blocks.size(); ++b) {
        const std::string where = fmt::format("block {}", b);
        std::visit(
            util::overloaded{
                [&](const Heading& h) { check(where, h.markup); },
                [&](const Paragraph& p) { check(where, p.markup); },
                [&](const Table& t) {
                    check(where + " caption", t.caption);
                    for (const auto& cell : t.header) check(where + " header", cell);
                    const std::size_t n = column_count(t);
                    for (std::size_t r = 0; r < t.rows.size(); ++r) {
                        if (t.rows[r].size() > n)
                            throw Error(fmt::format(
                                "plot::validate(TextPage): {} row {}: {} cells for {} columns",
                                where, r, t.rows[r].size(), n));
                        for (const auto& cell : t.rows[r]) check(where + " cell", cell);
                    }
                },
            },
            page.blocks[b]);
    }
}

namespace detail {
namespace {

constexpr std::string_view mono_family = "DejaVu Sans Mono";

// The running position on the current PDF page; opens pages as content arrives.
class Pager {
    cairo_t* cr_;
    const TextPage& page_;
    TextEngine& text_;
    bool open_ = false;
    int pages_ = 0;

public:
    Pager(cairo_t* cr, const TextPage& page, TextEngine& text)
        : cr_(cr),
          page_(page),
          text_(text),
          left(page.margin_in * 72),
          width((page.width_in - 2 * page.margin_in) * 72),
          top(page.margin_in * 72),
          bottom((page.height_in - page.margin_in) * 72) {}

    cairo_t* cr() const { return cr_; }
    int pages() const { return pages_; }
    bool at_top() const { return y <= top + 1e-6; }
    bool fits(double h) {
        open();
        return y + h <= bottom || at_top();
    }
    void open() {
        if (open_) return;
        open_ = true;
        ++pages_;
        y = top;
        cairo_rectangle(cr_, 0, 0, page_.width_in * 72, page_.height_in * 72);
        set_source(cr_, page_.style.background);
        cairo_fill(cr_);
        draw_footer();
    }
    void close() {
        if (!open_) return;
        cairo_show_page(cr_);
        open_ = false;
    }
    void next_page() {
        close();
        open();
    }
    // Room for h points: a new page when they do not fit on this one.
    void need(double h) {
        if (!fits(h)) next_page();
    }

    const double left, width, top, bottom;
    double y = 0;

private:
    void draw_footer() {
        if (page_.footer.empty()) return;
        const Style& st = page_.style;
        PangoLayout* l = text_.layout(
            {page_.footer, st.font.family, st.font.annotation, width, TextAlign::center});
        const TextSize s = TextEngine::size_of(l);
        TextEngine::draw_origin(cr_, l, left, bottom + (page_.margin_in * 72 - s.height) / 2,
                                st.text);
    }
};

// A wrapped layout drawn line by line, so that it may continue on the next page.
void flow(Pager& pager, PangoLayout* layout, Color color) {
    PangoLayoutIter* it = pango_layout_get_iter(layout);
    do {
        int y0 = 0, y1 = 0;
        pango_layout_iter_get_line_yrange(it, &y0, &y1);
        const int baseline = pango_layout_iter_get_baseline(it);
        PangoRectangle logical;
        pango_layout_iter_get_line_extents(it, nullptr, &logical);
        pager.need(double(y1 - y0) / PANGO_SCALE);
        set_source(pager.cr(), color);
        cairo_move_to(pager.cr(), pager.left + double(logical.x) / PANGO_SCALE,
                      pager.y + double(baseline - y0) / PANGO_SCALE);
        pango_cairo_show_layout_line(pager.cr(), pango_layout_iter_get_line_readonly(it));
        pager.y += double(y1 - y0) / PANGO_SCALE;
    } while (pango_layout_iter_next_line(it));
    pango_layout_iter_free(it);
}

void space(Pager& pager, double h) {
    if (!pager.at_top()) pager.y += h;
}

TextAlign align_of(const Table& t, std::size_t c) {
    const ColumnAlign a =
        c < t.align.size() ? t.align[c] : (c == 0 ? ColumnAlign::left : ColumnAlign::right);
    return a == ColumnAlign::left     ? TextAlign::left
           : a == ColumnAlign::center ? TextAlign::center
                                      : TextAlign::right;
}

class TableDrawer {
public:
    TableDrawer(Pager& pager, const Table& t, const Style& st, TextEngine& text)
        : pager_(pager), t_(t), st_(st), text_(text) {
        std::size_t n = t.header.size();
        for (const auto& row : t.rows) n = std::max(n, row.size());
        // Natural widths (no wrapping) and least widths (the widest word): columns take
        // their natural width when the table fits, and otherwise share what is left
        // above their least width in proportion to how much they would wrap.
        widths_.assign(n, 0);
        std::vector<double> least(n, 0);
        auto measure = [&](const std::vector<std::string>& row) {
            for (std::size_t c = 0; c < row.size(); ++c) {
                widths_[c] =
                    std::max(widths_[c], text_.measure(spec(row[c], -1, c)).width + 2 * hpad_);
                least[c] = std::max(least[c], text_.measure(spec(row[c], 1, c)).width + 2 * hpad_);
            }
        };
        measure(t.header);
        for (const auto& row : t.rows) measure(row);
        double total = 0, least_total = 0;
        for (std::size_t c = 0; c < n; ++c) {
            total += widths_[c];
            least_total += least[c];
        }
        if (total > pager.width) {
            const double spare = std::max(0.0, pager.width - least_total);
            for (std::size_t c = 0; c < n; ++c)
                widths_[c] = least[c] + (total > least_total ? spare * (widths_[c] - least[c]) /
                                                                   (total - least_total)
                                                             : 0);
        }
    }

    void draw() {
        header();
        for (const auto& row : t_.rows) {
            const double h = row_height(row);
            if (!pager_.fits(h)) {
                rule(0.8);
                pager_.next_page();
                header();
            }
            cells(row);
            pager_.y += h;
        }
        rule(0.8);
    }

private:
    TextSpec spec(const std::string& cell, double wrap, std::size_t c) const {
        return {cell, st_.font.family, st_.font.label, wrap, align_of(t_, c)};
    }
    PangoLayout* cell_layout(const std::string& cell, std::size_t c) {
        return text_.layout(spec(cell, widths_[c] - 2 * hpad_, c));
    }
    double row_height(const std::vector<std::string>& row) {
        double h = 0;
        for (std::size_t c = 0; c < row.size(); ++c)
            h = std::max(h, TextEngine::size_of(cell_layout(row[c], c)).height);
        return h + 2 * vpad_;
    }
    void cells(const std::vector<std::string>& row) {
        double x = pager_.left;
        for (std::size_t c = 0; c < row.size(); ++c) {
            TextEngine::draw_origin(pager_.cr(), cell_layout(row[c], c), x + hpad_,
                                    pager_.y + vpad_, st_.text);
            x += widths_[c];
        }
    }
    void rule(double width) {
        double total = 0;
        for (double w : widths_) total += w;
        cairo_t* cr = pager_.cr();
        cairo_move_to(cr, pager_.left, pager_.y);
        cairo_line_to(cr, pager_.left + total, pager_.y);
        cairo_set_line_width(cr, width);
        set_source(cr, st_.text);
        cairo_stroke(cr);
    }
    void header() {
        const double first = t_.rows.empty() ? 0 : row_height(t_.rows.front());
        if (t_.header.empty()) {
            pager_.need(first);
            rule(0.8);
            return;
        }
        std::vector<std::string> bold;
        for (const auto& cell : t_.header) bold.push_back("<b>" + cell + "</b>");
        const double h = row_height(bold);
        pager_.need(h + first);
        rule(0.8);
        cells(bold);
        pager_.y += h;
        rule(0.5);
    }

    Pager& pager_;
    const Table& t_;
    const Style& st_;
    TextEngine& text_;
    std::vector<double> widths_;
    const double hpad_ = 6, vpad_ = 2.5;
};

}  // namespace

int draw_text_page(cairo_t* cr, cairo_surface_t*, const TextPage& page, TextEngine& text) {
    const Style& st = page.style;
    Pager pager(cr, page, text);
    pager.open();
    const double body = st.font.label;
    if (!page.title.empty()) {
        flow(pager, text.layout({page.title, st.font.family, st.font.suptitle, pager.width}),
             st.text);
        pager.y += 0.8 * body;
    }
    for (const Block& block : page.blocks) {
        std::visit(util::overloaded{
                       [&](const Heading& h) {
                           PangoLayout* l = text.layout({"<b>" + h.markup + "</b>", st.font.family,
                                                         st.font.title, pager.width});
                           space(pager, 0.8 * body);
                           pager.need(TextEngine::size_of(l).height +
                                      2.5 * body);  // keep with what follows
                           flow(pager, l, st.text);
                           pager.y += 0.3 * body;
                       },
                       [&](const Paragraph& p) {
                           const std::string_view family =
                               p.monospace ? mono_family : std::string_view(st.font.family);
                           flow(pager,
                                text.layout({p.markup, family, p.monospace ? 0.9 * body : body,
                                             pager.width}),
                                st.text);
                           pager.y += 0.6 * body;
                       },
                       [&](const Table& t) {
                           if (!t.caption.empty()) {
                               flow(pager,
                                    text.layout({t.caption, st.font.family, body, pager.width}),
                                    st.text);
                               pager.y += 0.3 * body;
                           }
                           TableDrawer(pager, t, st, text).draw();
                           pager.y += 0.8 * body;
                       },
                   },
                   block);
    }
    pager.close();
    return pager.pages();
}

}  // namespace detail
}  // namespace quartic::plot
