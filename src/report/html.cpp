// SPDX-License-Identifier: BSD-3-Clause
#include "report/html.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "plot/markup.hpp"
#include "report/rich_text.hpp"

namespace quartic::report {
namespace {

namespace fs = std::filesystem;

// HTML shares XML's five escapes with Pango markup.
std::string html_escape(std::string_view text) { return plot::escape_markup(text); }

// Plain, readable at a phone's width, printable; no web font (the reader's serif).
constexpr std::string_view style_sheet = R"css(
body { font-family: "DejaVu Serif", Georgia, serif; color: #1b1b1b; background: #fff;
       max-width: 72rem; margin: 0 auto; padding: 1rem; line-height: 1.45; }
h1 { font-size: 1.6rem; margin: 0.5rem 0; }
h2 { font-size: 1.3rem; margin-top: 2rem; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.1rem; margin-bottom: 0.4rem; }
table { border-collapse: collapse; width: 100%; font-size: 0.9rem; }
caption { text-align: left; font-style: italic; padding-bottom: 0.3rem; }
th, td { border: 1px solid #ccc; padding: 0.25rem 0.5rem; text-align: left;
         vertical-align: top; }
td.case { min-width: 14rem; }
td.number { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
thead th { background: #f0f0f0; }
tr.failed { background: #fde8e8; }
tr.failed .verdict { color: #a00000; font-weight: bold; }
.verdict { white-space: nowrap; }
.table-scroll { overflow-x: auto; }
figure { margin: 0; }
figure img, figure video { max-width: 100%; height: auto; display: block;
                           border: 1px solid #e4e4e4; box-sizing: border-box; }
sub, sup { line-height: 0; }
details > summary { cursor: pointer; margin: 0.5rem 0; }
@media (max-width: 48rem) {
  .strip { overflow-x: auto; }
  .strip img { max-width: none; width: auto; height: 24rem; }
}
figcaption { margin-top: 0.4rem; font-size: 0.95rem; }
.files { font-size: 0.9rem; }
.files a { margin-right: 0.8rem; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 0.85rem; word-break: break-all; }
footer { margin-top: 3rem; font-size: 0.85rem; color: #444; }
@media print {
  body { max-width: none; padding: 0; }
  article { break-inside: avoid; }
  video, .files { display: none; }
  a { color: inherit; text-decoration: none; }
}
)css";

// Every byte of `text` for which keep(c) is false written as `mark` and two hex digits.
template <class Keep>
std::string hex_escaped(std::string_view text, char mark, Keep keep) {
    std::string out;
    for (const char c : text)
        out += keep(c) ? std::string(1, c)
                       : fmt::format("{}{:02X}", mark, unsigned(static_cast<unsigned char>(c)));
    return out;
}

// A URL path from a relative file path: percent-encoded outside RFC 3986's unreserved
// set (§2.3) and '/', so that nothing in a file name can end the attribute, start a
// query or fragment, or name a scheme.
std::string encode_path(std::string_view path) {
    return hex_escaped(path, '%', [](char c) {
        return ascii_alnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    });
}

// The link to `target` from the page's directory, with '/' separators and encoded, and
// "./" before it: a relative path in form as well as by its encoding.
std::string href(const fs::path& target, const fs::path& page_dir) {
    const fs::path t = fs::weakly_canonical(fs::absolute(target));
    const fs::path d = fs::weakly_canonical(fs::absolute(page_dir));
    return "./" + encode_path(t.lexically_relative(d).generic_string());
}

std::string title_of(const Rendered& r) {
    return r.experiment.figure.title.empty() ? r.experiment.name : r.experiment.figure.title;
}

// Ids from experiment names (file stems), one to one: letters, digits, '-' and '.'
// kept, any other byte written "_XX", so that "a b" and "a_b" differ.
std::string anchor(const std::string& name) {
    return "figure-" +
           hex_escaped(name, '_', [](char c) { return ascii_alnum(c) || c == '-' || c == '.'; });
}

bool has(const PageFigure& f, const std::string& name) {
    return std::find(f.files.begin(), f.files.end(), name) != f.files.end();
}

struct Row {
    const PageFigure* figure;
    const Metric* metric;
};

// One table of comparisons.
void append_rows(std::string& out, const std::vector<Row>& rows, std::string_view caption) {
    out += fmt::format(
        "<div class=\"table-scroll\">\n<table>\n<caption>{}</caption>\n"
        "<thead><tr><th scope=\"col\">figure</th><th scope=\"col\">case</th>"
        "<th scope=\"col\">max error</th><th scope=\"col\">RK4 energy drift</th>"
        "<th scope=\"col\">tolerance</th><th scope=\"col\">result</th></tr></thead>\n"
        "<tbody>\n",
        caption);
    for (const Row& r : rows) {
        const Metric& m = *r.metric;
        const std::string& name = r.figure->rendered->experiment.name;
        out += fmt::format(
            "<tr{}><th scope=\"row\"><a href=\"#{}\">{}</a></th><td class=\"case\">{}</td>"
            "<td class=\"number\">{}</td><td class=\"number\">{}</td><td class=\"number\">{}</td>"
            "<td class=\"verdict\">{}</td></tr>\n",
            m.passed() ? "" : " class=\"failed\"", anchor(name), html_escape(name),
            html_rich_text(m.name), html_escape(metric_number(m.value)),
            m.energy_drift == 0 ? "—" : html_escape(metric_number(m.energy_drift)),
            html_escape(metric_number(m.tolerance)), m.passed() ? "✓ pass" : "✗ FAILED");
    }
    out += "</tbody>\n</table>\n</div>\n";
}

// The comparisons: the failures open at the top, those within tolerance folded under
// their one-line summary.
void append_validation(std::string& out, const std::vector<PageFigure>& figures) {
    std::vector<Row> failed, passed;
    for (const PageFigure& f : figures)
        for (const Metric& m : f.rendered->built.metrics)
            (m.passed() ? passed : failed).push_back({&f, &m});
    const std::size_t total = failed.size() + passed.size();
    out += "<section aria-labelledby=\"validation\">\n<h2 id=\"validation\">Validation</h2>\n";
    if (total == 0) {
        out += "<p>No figure of this run carries a validation metric.</p>\n</section>\n";
        return;
    }
    const std::string summary = fmt::format(
        "{} of {} comparisons within tolerance{}.", passed.size(), total,
        failed.empty() ? std::string()
                       : fmt::format("; <strong>{} failed</strong>, listed first", failed.size()));
    const std::string about =
        "<p>Each comparison of a spectral solution with its reference: the largest "
        "disagreement over the samples drawn, the RK4 reference's energy drift, and the "
        "verdict against the experiment's tolerance.</p>\n";
    if (!failed.empty()) {
        out += "<p class=\"summary\">" + summary + "</p>\n" + about;
        append_rows(out, failed, "The comparisons that failed");
    }
    if (!passed.empty()) {
        out +=
            "<details>\n<summary>" +
            (failed.empty() ? summary
                            : fmt::format("The {} comparisons within tolerance", passed.size())) +
            "</summary>\n" + (failed.empty() ? about : std::string());
        append_rows(out, passed, "The comparisons within tolerance");
        out += "</details>\n";
    }
    out += "</section>\n";
}

// The figure's PNG, linked to itself at full size. A row of panels (a filmstrip: at least
// twice as wide as tall) keeps a readable height on a narrow screen and scrolls sideways
// instead of shrinking (the style sheet's `.strip`).
void append_image(std::string& out, const Rendered& r, const std::string& url,
                  const std::string& alt) {
    const plot::Figure& fig = r.built.figure;
    const long width = std::lround(fig.width_in * fig.dpi);
    const long height = std::lround(fig.height_in * fig.dpi);
    out += fmt::format(
        "<div class=\"image{}\"><a href=\"{}\"><img src=\"{}\" width=\"{}\" height=\"{}\" "
        "alt=\"{}\"></a></div>\n",
        width >= 2 * height ? " strip" : "", url, url, width, height, alt);
}

// The animation: the MP4 as a video whose poster is its first frame, nothing fetched
// before it plays but the MP4's header; the GIF is a link (append_links), never loaded
// beside it. The GIF alone is an image.
void append_animation(std::string& out, const PageFigure& f, const std::string& label,
                      const std::function<std::string(const std::string&)>& file) {
    const Experiment& e = f.rendered->experiment;
    const auto info = animation_info(e);
    if (!info) return;
    if (has(f, e.name + ".mp4")) {
        // Shown by a browser without <video>: a link, fetched only when followed.
        const std::string fallback = e.name + (has(f, e.name + ".gif") ? ".gif" : ".mp4");
        const std::string poster = has(f, poster_name(e))
                                       ? fmt::format(" poster=\"{}\"", file(poster_name(e)))
                                       : std::string();
        out += fmt::format(
            "<video controls loop preload=\"metadata\"{} width=\"{}\" height=\"{}\" "
            "aria-label=\"{} (animation)\">\n<source src=\"{}\" type=\"video/mp4\">\n"
            "<p>The animation as <a href=\"{}\">{}</a>.</p>\n</video>\n",
            poster, info->width, info->height, label, file(e.name + ".mp4"), file(fallback),
            fallback.ends_with(".gif") ? "GIF" : "MP4");
    } else if (has(f, e.name + ".gif")) {
        out += fmt::format("<img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{} (animation)\">\n",
                           file(e.name + ".gif"), info->width, info->height, label);
    }
}

// The links to the figure's files and to its experiment: the copy beside the figure
// when the run wrote one, else the file read (none for standard input).
void append_links(std::string& out, const PageFigure& f, const fs::path& page_dir,
                  const std::function<std::string(const std::string&)>& file) {
    const Experiment& e = f.rendered->experiment;
    out += "<p class=\"files\">";
    for (const auto& [ext, label] : {std::pair{".png", "PNG"},
                                     {".pdf", "PDF"},
                                     {".svg", "SVG"},
                                     {".json", "JSON"},
                                     {".mp4", "MP4"},
                                     {".gif", "GIF"}})
        if (has(f, e.name + ext))
            out += fmt::format("<a href=\"{}\">{}</a>", file(e.name + ext), label);
    if (has(f, experiment_copy_name(e)))
        out += fmt::format("<a href=\"{}\">experiment ({})</a>", file(experiment_copy_name(e)),
                           html_escape(experiment_copy_name(e)));
    else if (from_stdin(e))  // no file to link: the name alone
        out += fmt::format("experiment ({})", html_escape(e.file.string()));
    else
        out += fmt::format("<a href=\"{}\">experiment ({})</a>", href(e.file, page_dir),
                           html_escape(e.file.filename().string()));
    out += "</p>\n";
}

void append_figure(std::string& out, const PageFigure& f, const fs::path& page_dir,
                   const PageSettings& s) {
    const Rendered& r = *f.rendered;
    const Experiment& e = r.experiment;
    // Attributes take the text with its equations named and its scripts as written.
    const std::string label = html_escape(named_equations(title_of(r)));
    const std::string alt = html_escape(
        named_equations(title_of(r) + (e.figure.caption.empty() ? "" : ". " + e.figure.caption)));
    const auto file = [&](const std::string& name) { return href(s.dir / name, page_dir); };
    out +=
        fmt::format("<article id=\"{}\">\n<h3>{}</h3>\n<figure>\n", anchor(e.name),
                    e.figure.title.empty() ? html_escape(e.name) : html_rich_text(e.figure.title));
    if (has(f, e.name + ".png")) append_image(out, r, file(e.name + ".png"), alt);
    append_animation(out, f, label, file);
    if (!e.figure.caption.empty())
        out += fmt::format("<figcaption>{}</figcaption>\n", html_rich_text(e.figure.caption));
    out += "</figure>\n";
    append_links(out, f, page_dir, file);
    out += "</article>\n";
}

void append_footer(std::string& out, const std::vector<PageFigure>& figures,
                   const PageSettings& s) {
    out += fmt::format("<footer>\n<p>Made by quartic-report {}.</p>\n", html_escape(s.version));
    out +=
        "<div class=\"table-scroll\">\n<table>\n<caption>The experiment files and the "
        "SHA-256 of their bytes</caption>\n<thead><tr><th scope=\"col\">experiment</th>"
        "<th scope=\"col\">SHA-256</th></tr></thead>\n<tbody>\n";
    for (const PageFigure& f : figures)
        out += fmt::format("<tr><th scope=\"row\">{}</th><td><code>{}</code></td></tr>\n",
                           html_escape(f.rendered->experiment.file.filename().string()),
                           html_escape(f.experiment_sha256));
    out += "</tbody>\n</table>\n</div>\n</footer>\n";
}

}  // namespace

std::string report_html(const std::vector<PageFigure>& figures, const fs::path& page_file,
                        const PageSettings& settings) {
    const fs::path page_dir = page_file.has_parent_path() ? page_file.parent_path() : ".";
    std::string out =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<title>quartic-report: figures and validation</title>\n<style>";
    out += style_sheet;
    out +=
        "</style>\n</head>\n<body>\n<header>\n<h1>quartic-report: figures and "
        "validation</h1>\n";
    out += fmt::format(
        "<p>{} figure{} from the spectral solutions of the quartic potential, "
        "with the comparisons that check them.</p>\n</header>\n<main>\n",
        figures.size(), figures.size() == 1 ? "" : "s");
    append_validation(out, figures);
    out += "<section aria-labelledby=\"figures\">\n<h2 id=\"figures\">Figures</h2>\n";
    for (const PageFigure& f : figures) append_figure(out, f, page_dir, settings);
    out += "</section>\n</main>\n";
    append_footer(out, figures, settings);
    out += "</body>\n</html>\n";
    return out;
}

}  // namespace quartic::report
