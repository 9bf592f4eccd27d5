// SPDX-License-Identifier: BSD-3-Clause
#include "report/pipeline.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "plot/render.hpp"
#include "plot/style.hpp"
#include "report/figures/builders.hpp"
#include "report/kinds/work.hpp"
#include "report/parallel.hpp"
#include "report/provenance.hpp"
#include "report/rich_text.hpp"
#include "report/style_file.hpp"
#include "video/gif.hpp"
#include "video/mp4.hpp"

namespace quartic::report {
namespace {

plot::PdfMetadata metadata(const std::string& title, const std::string& author) {
    plot::PdfMetadata meta;
    meta.title = title;
    meta.author = author;
    meta.creator = fmt::format("quartic-report {}", program_version());
    return meta;
}

Json metric_json(const Metric& m) {
    return Json::object({{"name", m.name},
                         {"value", m.value},
                         {"tolerance", m.tolerance},
                         {"energy_drift", m.energy_drift},
                         {"passed", m.passed()}});
}

plot::TextPage metrics_page(const std::vector<const Rendered*>& figures) {
    plot::TextPage page;
    page.title = "quartic-report: validation";
    page.blocks.push_back(plot::Paragraph{
        "Every figure that compares the spectral solutions with a reference lists its "
        "measurements here: the largest disagreement over the samples drawn, the energy "
        "drift of the RK4 reference beside it, and the verdict against the tolerance its "
        "experiment file states. The figures follow, one per page."});
    std::size_t count = 0, failed = 0;
    std::vector<plot::Block> tables;
    for (const Rendered* f : figures) {
        const Rendered& r = *f;
        if (r.built.metrics.empty()) continue;
        plot::Table table;
        table.header = {"case", "max error", "RK4 energy drift", "tolerance", "result"};
        table.align = {plot::ColumnAlign::left, plot::ColumnAlign::right, plot::ColumnAlign::right,
                       plot::ColumnAlign::right, plot::ColumnAlign::center};
        for (const Metric& m : r.built.metrics) {
            ++count;
            failed += m.passed() ? 0 : 1;
            table.rows.push_back({pango_rich_text(m.name, page.style.font.label),
                                  metric_number(m.value),
                                  m.energy_drift == 0 ? "—" : metric_number(m.energy_drift),
                                  metric_number(m.tolerance), m.passed() ? "pass" : "<b>FAIL</b>"});
        }
        tables.push_back(plot::Heading{plot::escape_markup(r.experiment.name)});
        tables.push_back(std::move(table));
    }
    if (count == 0) {
        page.blocks.push_back(
            plot::Paragraph{"No figure in this report carries a validation metric."});
        return page;
    }
    page.blocks.push_back(plot::Paragraph{
        fmt::format("{} of {} comparisons within tolerance.", count - failed, count)});
    for (auto& block : tables) page.blocks.push_back(std::move(block));
    return page;
}

}  // namespace

std::string metric_number(double x) {
    return x == 0 ? std::string("0") : plot::with_minus_signs(fmt::format("{:.3g}", x));
}

void apply_formats(Experiment& e, const Formats& formats) {
    if (formats.animation) set_animation(e, *formats.animation);
}

std::vector<std::string> output_names(const Experiment& e, const Formats& formats) {
    std::vector<std::string> names;
    if (formats.png) names.push_back(e.name + ".png");
    if (formats.pdf) names.push_back(e.name + ".pdf");
    if (formats.svg) names.push_back(e.name + ".svg");
    names.push_back(e.name + ".json");
    for (std::string& n : animation_names(e)) names.push_back(std::move(n));
    return names;
}

namespace {

// Without a style sheet, the paper style's family must draw (docs/design.md §4, "Pango"):
// with no font installed Pango draws every glyph as a box. A sheet's family is checked by
// load_style.
void check_paper_font(const Experiment& e, const plot::Style& paper) {
    if (plot::font_available(paper.font.family)) return;
    throw InputError({Diagnostic{
        e.file.string(), Position{},
        fmt::format("expected the paper style's font family '{}' installed on this machine, got "
                    "no font of it that draws Latin letters (install it, Debian's "
                    "fonts-dejavu-core, or name an installed family in a style sheet, 'style:')",
                    paper.font.family)}});
}

}  // namespace

Rendered build_experiment(const Experiment& e) {
    plot::Style style;  // the paper style
    if (e.figure.style) style = load_style(*e.figure.style);
    // The figure's size, dpi and style are set by the builder (detail::make_figure). The
    // font is checked after: computing needs none, so it overlaps the fonts' loading.
    Rendered r{e, build_figure(e, style)};
    if (!e.figure.style) check_paper_font(e, style);
    return r;
}

Json figure_document(const Rendered& r) {
    Json metrics = Json::array();
    for (const Metric& m : r.built.metrics) metrics.push_back(metric_json(m));
    return Json::object({{"name", r.experiment.name},
                         {"kind", std::string(r.experiment.kind())},
                         {"title", r.experiment.figure.title},
                         {"data", r.built.data},
                         {"metrics", std::move(metrics)},
                         {"provenance", json_provenance(r.experiment)}});
}

std::string figure_json(const Rendered& r) { return dump(figure_document(r)) + "\n"; }

// Each file says how it was made (provenance.hpp).
OutputFile render_png(const Rendered& r) {
    const Experiment& e = r.experiment;
    plot::PngOptions png;
    png.text = png_provenance(e);
    return {e.name + ".png", plot::render_png_bytes(r.built.figure, png)};
}

OutputFile render_pdf(const Rendered& r) {
    const Experiment& e = r.experiment;
    plot::PdfMetadata meta = metadata(e.figure.title, e.figure.author);
    meta.subject = provenance_line(e);
    return {e.name + ".pdf", plot::render_pdf_bytes(r.built.figure, meta)};
}

OutputFile render_svg(const Rendered& r) {
    const Experiment& e = r.experiment;
    return {
        e.name + ".svg",
        plot::render_svg_bytes(r.built.figure, fmt::format("quartic-report {}; {}",
                                                           program_version(), provenance_line(e)))};
}

// The unpremultiplication is plot/png.cpp's (its convert_row), kept equal to it.
Pixels png_pixels(const Rendered& r) {
    const plot::Raster raster = plot::render_raster(r.built.figure);
    Pixels out{raster.width, raster.height, std::vector<std::uint8_t>(raster.pixels.size() * 4)};
    std::uint8_t* p = out.rgba.data();
    for (const std::uint32_t px : raster.pixels) {
        const unsigned a = px >> 24;
        unsigned rgb[3] = {(px >> 16) & 0xff, (px >> 8) & 0xff, px & 0xff};
        for (unsigned& c : rgb) {
            if (a != 255 && a != 0) c = (c * 255 + a / 2) / a;
            *p++ = std::uint8_t(c);
        }
        *p++ = std::uint8_t(a);
    }
    return out;
}

std::vector<OutputJob> output_jobs(const Rendered& r, Formats formats,
                                   const FrameDone& frame_done) {
    std::vector<OutputJob> jobs;
    for (const auto& [wanted, render, raster] :
         {std::tuple{formats.png, &render_png, true}, std::tuple{formats.pdf, &render_pdf, false},
          std::tuple{formats.svg, &render_svg, false}})
        if (wanted)
            jobs.push_back({[&r, render = render] { return std::vector{render(r)}; }, raster});
    jobs.push_back({[&r] {
        return std::vector{OutputFile{r.experiment.name + ".json", figure_json(r)}};
    }});
    if (animation_info(r.experiment))
        jobs.push_back({[&r, frame_done] { return animation_outputs(r, frame_done); }, true});
    return jobs;
}

std::vector<OutputFile> render_outputs(const Rendered& r, Formats formats,
                                       const FrameDone& frame_done) {
    std::vector<OutputFile> files;
    for (const OutputJob& job : output_jobs(r, formats, frame_done))
        for (OutputFile& f : job.render()) files.push_back(std::move(f));
    return files;
}

std::string experiment_copy_name(const Experiment& e) { return e.name + ".yaml"; }

std::string poster_name(const Experiment& e) { return e.name + ".poster.png"; }

bool writes_mp4(const Experiment& e) {
    const auto plan = animation_info(e);
    return plan && plan->writes(AnimationFormat::mp4);
}

std::vector<std::string> page_output_names(const Experiment& e, PageFiles files) {
    std::vector<std::string> names;
    if (files.experiment) names.push_back(experiment_copy_name(e));
    if (files.poster) names.push_back(poster_name(e));
    return names;
}

std::vector<OutputFile> page_outputs(const Rendered& r, PageFiles files) {
    const Experiment& e = r.experiment;
    std::vector<OutputFile> out;
    if (files.experiment) out.push_back({experiment_copy_name(e), e.text});
    if (files.poster) {
        if (!r.built.animation)
            throw std::logic_error(e.file.string() + ": a poster asked for without an animation");
        plot::PngOptions png;
        png.text = png_provenance(e);
        out.push_back({poster_name(e), plot::render_png_bytes(r.built.animation(0), png)});
    }
    return out;
}

namespace {

std::unique_ptr<video::AnimationWriter> animation_writer(AnimationFormat f, int width, int height,
                                                         int fps) {
    if (f == AnimationFormat::gif) return std::make_unique<video::GifEncoder>(width, height, fps);
    return std::make_unique<video::Mp4Encoder>(width, height, fps);
}

}  // namespace

std::vector<OutputFile> animation_outputs(const Rendered& r, const FrameDone& frame_done,
                                          int workers) {
    const Experiment& e = r.experiment;
    const auto plan = animation_info(e);
    if (!plan) return {};
    if (!r.built.animation)
        throw std::logic_error(e.file.string() +
                               ": the figure was built before its animation was asked for");
    // Each frame rendered once and handed to every writer, in the order asked: the clip is
    // never held whole.
    std::vector<std::unique_ptr<video::AnimationWriter>> writers;
    for (AnimationFormat f : plan->formats)
        writers.push_back(animation_writer(f, plan->width, plan->height, plan->fps));
    // Frames are drawn ahead on worker threads while this one encodes them in order. A
    // frame's 3D view waits on llvmpipe's rasterizer, one for the process, and render3d's
    // module lends its GL contexts (one a core) to the threads that draw; so there is one
    // worker more than the cores, at most the animation_workers the memory estimate counts
    // (kinds/work.hpp), and it draws a frame's 2D part while the others wait
    // (docs/design.md §4). The worker that drew a frame also prepares it for each writer
    // (the GIF's compositing and palette, the MP4's YUV planes), so that this thread keeps
    // only what depends on the frames before. A frame depends on k alone, so the bytes do
    // not depend on the number of workers.
    if (workers <= 0)
        workers = std::min(int(std::thread::hardware_concurrency()) + 1, animation_workers);
    using Prepared = std::vector<std::unique_ptr<video::PreparedFrame>>;
    ordered_pipeline(
        plan->frames, workers, 2 * workers,
        [&](int k) {
            Prepared prepared;
            plot::draw_in_kept_raster(r.built.animation(k), [&](const plot::Raster& frame) {
                const video::Frame view{frame.pixels.data(), frame.width, frame.height,
                                        frame.stride()};
                for (const auto& w : writers) prepared.push_back(w->prepare(view, k));
            });
            return prepared;
        },
        [&](int, Prepared& prepared) {
            for (std::size_t i = 0; i < writers.size(); ++i)
                writers[i]->add(std::move(prepared[i]));
            if (frame_done) frame_done();
        },
        // The MP4 writer's libav loads while the first frames are drawn, not before them.
        [&] {
            for (const auto& w : writers) w->open();
        });
    const std::vector<std::string> names = animation_names(e);
    std::vector<OutputFile> files;
    for (std::size_t i = 0; i < writers.size(); ++i)
        files.push_back({names[i], writers[i]->finish()});
    return files;
}

std::string report_pdf(const std::vector<const Rendered*>& figures) {
    std::vector<plot::Page> pages{metrics_page(figures)};
    for (const Rendered* f : figures) {
        const Rendered& r = *f;
        plot::Figure fig = r.built.figure;
        const FigureSettings& s = r.experiment.figure;
        // The title is the figure's suptitle already; the caption goes below the panels.
        if (!s.caption.empty()) {
            // Its scripts and equation labels set as the HTML page sets them (rich_text.hpp).
            fig.caption = pango_rich_text(s.caption, fig.style.font.label);
            fig.height_in += 0.9;  // room for the caption below the panels
        }
        pages.push_back(std::move(fig));
    }
    const std::string author =
        figures.empty() ? std::string() : figures.front()->experiment.figure.author;
    return plot::render_pdf_bytes(pages,
                                  metadata("quartic-report: figures and validation", author));
}

}  // namespace quartic::report
