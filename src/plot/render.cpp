// SPDX-License-Identifier: BSD-3-Clause
#include "plot/render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>
#include <fmt/format.h>

#include "plot/detail/cairo_ptr.hpp"
#include "plot/detail/draw.hpp"
#include "plot/detail/kept.hpp"
#include "plot/detail/layout.hpp"
#include "util/overloaded.hpp"
#include "plot/detail/text_page.hpp"
#include "plot/error.hpp"
#include "plot/markup.hpp"

namespace quartic::plot {
namespace {

void check_status(cairo_status_t status, const char* who) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw Error(fmt::format("plot::{}: cairo: {}", who, cairo_status_to_string(status)));
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

void set_metadata(cairo_surface_t* pdf, const PdfMetadata& m) {
    const std::pair<cairo_pdf_metadata_t, const std::string*> fields[] = {
        {CAIRO_PDF_METADATA_TITLE, &m.title},
        {CAIRO_PDF_METADATA_AUTHOR, &m.author},
        {CAIRO_PDF_METADATA_SUBJECT, &m.subject},
        {CAIRO_PDF_METADATA_KEYWORDS, &m.keywords},
        {CAIRO_PDF_METADATA_CREATOR, &m.creator},
        // Without these Cairo 1.16 stamps the current time (docs/design.md §4).
        {CAIRO_PDF_METADATA_CREATE_DATE, &m.date},
        {CAIRO_PDF_METADATA_MOD_DATE, &m.date},
    };
    for (const auto& [key, value] : fields)
        if (!value->empty()) cairo_pdf_surface_set_metadata(pdf, key, value->c_str());
}

struct PageSize {
    double w, h;  // points
};

PageSize size_of(const Page& page) {
    return std::visit(
        [](const auto& p) {
            return PageSize{p.width_in * 72, p.height_in * 72};
        },
        page);
}

void draw_page(cairo_t* cr, cairo_surface_t* pdf, const Page& page, detail::TextEngine& text) {
    const PageSize size = size_of(page);
    cairo_pdf_surface_set_size(pdf, size.w, size.h);
    std::visit(util::overloaded{
                   [&](const Figure& fig) {
                       const FigureLayout layout = detail::layout_figure(fig, text, 1.0);
                       detail::draw_figure(cr, fig, layout, text);
                       cairo_show_page(cr);
                   },
                   [&](const TextPage& p) { detail::draw_text_page(cr, pdf, p, text); },
               },
               page);
}

// Cairo 1.16 names SVG surfaces, images and patterns by their process-wide unique ids,
// which depend on everything drawn before in the process; renumbered here by first use
// (in `id="X"` and `#X`), so that the same figure gives the same bytes in any run.
std::string stable_svg_ids(const std::string& svg) {
    static constexpr std::string_view prefixes[] = {"surface", "image", "pattern", "source"};
    std::vector<std::pair<std::string, std::string>> renumbered;  // (old, new) per prefix
    std::string out;
    out.reserve(svg.size());
    std::size_t i = 0;
    while (i < svg.size()) {
        const bool after_ref =
            i > 0 && (svg[i - 1] == '#' || (i >= 4 && svg.compare(i - 4, 4, "id=\"") == 0));
        std::size_t matched = 0;
        if (after_ref)
            for (std::string_view p : prefixes)
                if (svg.compare(i, p.size(), p) == 0 && i + p.size() < svg.size() &&
                    std::isdigit(static_cast<unsigned char>(svg[i + p.size()]))) {
                    matched = p.size();
                    break;
                }
        if (matched == 0) {
            out += svg[i++];
            continue;
        }
        std::size_t end = i + matched;
        while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
        const std::string name = svg.substr(i, end - i), prefix = svg.substr(i, matched);
        auto it = std::find_if(renumbered.begin(), renumbered.end(),
                               [&](const auto& r) { return r.first == name; });
        if (it == renumbered.end()) {
            const auto same_prefix =
                std::count_if(renumbered.begin(), renumbered.end(), [&](const auto& r) {
                    return r.second.compare(0, prefix.size(), prefix) == 0 &&
                           std::isdigit(static_cast<unsigned char>(r.second[prefix.size()]));
                });
            renumbered.emplace_back(name, prefix + std::to_string(same_prefix + 1));
            it = renumbered.end() - 1;
        }
        out += it->second;
        i = end;
    }
    return out;
}

// The figure's size in pixels at fig.dpi.
struct PixelSize {
    int w, h;
};

PixelSize pixel_size(const Figure& fig) {
    return {static_cast<int>(std::lround(fig.width_in * fig.dpi)),
            static_cast<int>(std::lround(fig.height_in * fig.dpi))};
}

// The figure drawn at fig.dpi into `storage` (docs/design.md §4).
Raster draw_raster(const Figure& fig, std::vector<std::uint32_t>&& storage) {
    validate(fig);
    const auto [w, h] = pixel_size(fig);
    if (w < 1 || h < 1)
        throw Error(fmt::format("plot::render_raster: figure of {}x{} pixels", w, h));
    Raster raster(w, h, std::move(storage));
    const detail::SurfacePtr surface(
        cairo_image_surface_create_for_data(reinterpret_cast<unsigned char*>(raster.pixels.data()),
                                            CAIRO_FORMAT_ARGB32, w, h, raster.stride()));
    check_status(cairo_surface_status(surface.get()), "render_raster");
    {
        const detail::ContextPtr cr(cairo_create(surface.get()));
        const double scale = fig.dpi / 72;
        cairo_scale(cr.get(), scale, scale);
        detail::TextEngine& text = detail::TextEngine::kept(cr.get());
        const FigureLayout layout = detail::layout_figure(fig, text, scale);
        detail::draw_figure(cr.get(), fig, layout, text);
        check_status(cairo_status(cr.get()), "render_raster");
    }
    cairo_surface_flush(surface.get());
    return raster;
}

}  // namespace

Raster render_raster(const Figure& fig) { return draw_raster(fig, {}); }

// PNGs and frames are drawn into kept storage (detail::Kept): the smallest that holds the
// figure, else the largest, which the raster then replaces.
void draw_in_kept_raster(const Figure& fig, const std::function<void(Raster&)>& use) {
    static detail::Kept<std::vector<std::uint32_t>> kept;
    const PixelSize size = pixel_size(fig);
    const double n = double(size.w) * double(size.h);
    std::optional<std::vector<std::uint32_t>> storage =
        kept.take([n](const std::vector<std::uint32_t>& v) {
            const auto c = static_cast<double>(v.capacity());
            return c >= n ? 1e30 - c : c;
        });
    Raster raster = draw_raster(fig, storage ? std::move(*storage) : std::vector<std::uint32_t>{});
    struct GiveBack {
        Raster& raster;
        ~GiveBack() {
            if (raster.pixels.capacity() > 0) kept.give_back(std::move(raster.pixels));
        }
    } give_back{raster};
    use(raster);
}

// The encoder writes its stream over the pixels it has read (encode_png of a Raster&&).
std::string render_png_bytes(const Figure& fig, const PngOptions& options) {
    std::string png;
    draw_in_kept_raster(fig, [&](Raster& r) { png = encode_png(std::move(r), fig.dpi, options); });
    return png;
}

std::string render_pdf_bytes(const std::vector<Page>& pages, const PdfMetadata& meta) {
    if (pages.empty()) throw Error("plot::render_pdf_bytes: no pages");
    for (const Page& page : pages) std::visit([](const auto& p) { validate(p); }, page);
    std::string bytes;
    const PageSize first = size_of(pages.front());
    const detail::SurfacePtr pdf(
        cairo_pdf_surface_create_for_stream(append_bytes, &bytes, first.w, first.h));
    check_status(cairo_surface_status(pdf.get()), "render_pdf_bytes");
    set_metadata(pdf.get(), meta);
    {
        const detail::ContextPtr cr(cairo_create(pdf.get()));
        detail::TextEngine& text = detail::TextEngine::kept(cr.get());
        for (const Page& page : pages) draw_page(cr.get(), pdf.get(), page, text);
        check_status(cairo_status(cr.get()), "render_pdf_bytes");
    }
    cairo_surface_finish(pdf.get());
    check_status(cairo_surface_status(pdf.get()), "render_pdf_bytes");
    return bytes;
}

std::string render_pdf_bytes(const Figure& fig, const PdfMetadata& meta) {
    return render_pdf_bytes(std::vector<Page>{fig}, meta);
}

std::string render_svg_bytes(const Figure& fig, std::string_view metadata) {
    validate(fig);
    std::string bytes;
    const PageSize size = size_of(fig);
    {
        const detail::SurfacePtr svg(
            cairo_svg_surface_create_for_stream(append_bytes, &bytes, size.w, size.h));
        check_status(cairo_surface_status(svg.get()), "render_svg_bytes");
        cairo_svg_surface_set_document_unit(svg.get(), CAIRO_SVG_UNIT_PT);
        {
            const detail::ContextPtr cr(cairo_create(svg.get()));
            detail::TextEngine& text = detail::TextEngine::kept(cr.get());
            const FigureLayout layout = detail::layout_figure(fig, text, 1.0);
            detail::draw_figure(cr.get(), fig, layout, text);
            cairo_show_page(cr.get());
            check_status(cairo_status(cr.get()), "render_svg_bytes");
        }
        cairo_surface_finish(svg.get());
        check_status(cairo_surface_status(svg.get()), "render_svg_bytes");
    }
    std::string svg = stable_svg_ids(bytes);
    const std::size_t open = svg.find("<svg ");
    const std::size_t end = open == std::string::npos ? open : svg.find('>', open);
    if (!metadata.empty() && end != std::string::npos)
        svg.insert(end + 1, "\n<metadata>" + escape_markup(metadata) + "</metadata>");
    return svg;
}

}  // namespace quartic::plot
