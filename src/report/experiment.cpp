// SPDX-License-Identifier: BSD-3-Clause
#include "report/experiment.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "report/kinds/readers.hpp"
#include "report/sha256.hpp"
#include "report/yaml_tree.hpp"

namespace quartic::report {

namespace fs = std::filesystem;

namespace {

constexpr int max_pixels_per_side = 16384;

std::string kinds_list() { return fmt::format("one of {}", fmt::join(kind_names(), ", ")); }

std::optional<ExperimentSpec> read_kind(MapReader& top) {
    const auto f = top.required("kind", kinds_list());
    if (!f) return std::nullopt;
    const auto text = read_text(*f, top.diagnostics());
    if (!text) return std::nullopt;
    if (auto spec = default_spec(*text)) return spec;
    const auto near = closest_name(*text, kind_names());
    const std::string hint = near ? fmt::format(" (did you mean '{}'?)", *near) : "";
    top.diagnostics().error(f->at, fmt::format("expected 'kind' to be {}, got unknown kind '{}'{}",
                                               kinds_list(), *text, hint));
    return std::nullopt;
}

// A style path, relative to the experiment's directory, that must name a file.
std::optional<fs::path> read_style(MapReader& top, const fs::path& directory) {
    const auto f = top.field("style");
    if (!f) return std::nullopt;
    const auto text = read_text(*f, top.diagnostics());
    if (!text) return std::nullopt;
    const fs::path path = (directory / *text).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        top.diagnostics().error(
            f->at, fmt::format("expected 'style' to name a style file, got '{}' (no file {})",
                               *text, path.string()));
        return std::nullopt;
    }
    return path;
}

// One text key of an accepted fault: present and a non-empty string.
std::optional<std::string> accepted_text(MapReader& m, std::string_view key,
                                         std::string_view expected) {
    const auto f = m.required(key, expected);
    if (!f) return std::nullopt;
    std::optional<std::string> value = read_text(*f, m.diagnostics());
    if (value && value->empty()) {
        m.diagnostics().error(f->at,
                              fmt::format("expected {} to be {}, got ''", f->subject, expected));
        return std::nullopt;
    }
    return value;
}

std::optional<plot::LayoutAcceptance> read_accepted(const YamlNode& item, const std::string& owner,
                                                    Diagnostics& diag) {
    MapReader m(item, diag, owner);
    constexpr std::string_view rules = "one of overlap, on_data, off_canvas, sparse";
    std::optional<plot::LayoutRule> rule;
    if (const auto f = m.required("rule", rules)) {
        if (const auto name = read_text(*f, diag)) rule = plot::rule_named(*name);
        if (!rule)
            diag.error(f->at, fmt::format("expected {} to be {}, got {}", f->subject, rules,
                                          describe(*f->node)));
    }
    const auto text = accepted_text(m, "text", "the text the warning quotes");
    // Required, so that every accepted fault says why; the file keeps it.
    const auto reason = accepted_text(m, "reason", "why the layout is right as it is");
    const bool known = m.reject_unknown(owner);
    if (!known || !rule || !text || !reason) return std::nullopt;
    return plot::LayoutAcceptance{*rule, *text};
}

// `layout_accept`: the layout faults the author accepts, each with its reason.
std::vector<plot::LayoutAcceptance> read_layout_accept(MapReader& top) {
    return detail::read_items<plot::LayoutAcceptance>(
        top, "layout_accept", "accepted fault", 1, 16,
        "{rule: on_data, text: 'label', reason: 'why'}", false, read_accepted);
}

FigureSettings read_figure(MapReader& top, const std::optional<ExperimentSpec>& spec,
                           const fs::path& directory) {
    FigureSettings s;
    read_keys(top, FigureSettings::keys(), s);
    const auto size = top.pair("size", default_size(spec.value_or(ArchetypesSpec{})),
                               {"width_in", "height_in"}, Bounds::closed(1, 40), false);
    s.width_in = size[0];
    s.height_in = size[1];
    s.style = read_style(top, directory);
    s.layout_accept = read_layout_accept(top);

    const double widest = std::max(s.width_in, s.height_in) * s.dpi;
    if (widest > max_pixels_per_side && top.has("size"))
        top.diagnostics().error(
            top.key_position("size"),
            fmt::format("expected at most {} pixels per side, got {} (size {} x {} in at dpi {})",
                        max_pixels_per_side, widest, s.width_in, s.height_in, s.dpi));
    return s;
}

const YamlReadOptions experiment_yaml{std::uintmax_t{1} << 20, 64, 20, "a mapping with 'kind'"};

// docs/design.md §3, "Costs": the kind's buffers and the rasters the outputs hold at once:
// the PNG's, and the 3D views one after another at its dpi (the PDF embeds the same).
Cost memory_cost(const Work& w, const FigureSettings& s) {
    const double width = s.width_in * s.dpi, height = s.height_in * s.dpi;
    const double rasters = raster_bytes_per_pixel * width * height +
                           views_bytes(w.views.count, view_pixels(w.views, width, height));
    Cost c{w.memory_bytes.value + rasters, {}};
    std::vector<std::string_view> figure{"dpi", "size"};
    figure.insert(figure.end(), w.views.keys.begin(), w.views.keys.end());
    const auto& kind = w.memory_bytes.keys;
    const bool figure_first = rasters >= w.memory_bytes.value;
    for (const auto* part : {figure_first ? &figure : &kind, figure_first ? &kind : &figure})
        c.keys.insert(c.keys.end(), part->begin(), part->end());
    return c;
}

// docs/design.md §3, "Costs": the title and the kind's labels shaped in every drawing of the
// figure (its outputs, each animation frame), the caption once (the report's page).
Cost text_cost(const Work& w, const FigureSettings& s) {
    const double drawings = still_drawings + w.animation_frames;
    const double title = drawings * code_points(s.title);
    const double labels = drawings * w.text_code_points.value;
    const double caption = code_points(s.caption);
    struct Part {
        double value;
        std::vector<std::string_view> keys;
    };
    std::vector<Part> parts{
        {title, {"title"}}, {labels, w.text_code_points.keys}, {caption, {"caption"}}};
    std::stable_sort(parts.begin(), parts.end(),
                     [](const Part& a, const Part& b) { return a.value > b.value; });
    Cost c{shaping_seconds_per_code_point * (title + labels + caption), {}};
    for (const Part& p : parts) c.keys.insert(c.keys.end(), p.keys.begin(), p.keys.end());
    if (w.animation_frames > 0) c.keys.push_back("animation_frames");
    return c;
}

// Everything after parsing; `file` names the source and anchors relative paths.
// docs/design.md §3, "Costs": an estimate beyond a budget is refused at the first of its
// keys the file gives (else at `kind`), naming the estimate, the budget and the key.
void check_work(MapReader& top, const Work& w, const Cost& memory, const Cost& text) {
    struct Item {
        const Cost& cost;
        double budget;
        std::string_view what;
    };
    const Item items[] = {
        {w.rk4_steps, rk4_step_budget, "RK4 steps"},
        {memory, memory_budget, "bytes held at once"},
        {w.frame_pixels, frame_pixel_budget, "animation pixels (frames x width x height)"},
        {text, text_second_budget, "seconds of text shaping"},
    };
    for (const Item& i : items) {
        if (!(i.cost.value > i.budget)) continue;
        const auto given = std::find_if(i.cost.keys.begin(), i.cost.keys.end(),
                                        [&](std::string_view k) { return top.has(k); });
        top.diagnostics().error(
            top.key_position(given != i.cost.keys.end() ? *given : "kind"),
            fmt::format("expected at most {:.3g} {} per experiment (about a minute and 1 GiB on "
                        "two cores), got an estimated {:.3g} from '{}'",
                        i.budget, i.what, i.cost.value, fmt::join(i.cost.keys, "', '")));
    }
}

Experiment experiment_from_yaml(const YamlNode& root, const fs::path& file) {
    Diagnostics diag(file.string(), experiment_yaml.max_errors);
    if (!root.is_mapping()) {
        diag.error(root.position, fmt::format("expected {}, got {}", experiment_yaml.expected_root,
                                              describe(root)));
        diag.throw_if_any();
    }
    Experiment e;
    e.file = file;
    e.name = file.stem().string();
    e.directory = file.has_parent_path() ? file.parent_path() : fs::path(".");

    MapReader top(root, diag);
    auto spec = read_kind(top);
    e.figure = read_figure(top, spec, e.directory);
    if (spec) {
        read_spec(top, *spec);
        if (diag.empty()) {
            const Work w = estimate_work(*spec, e.figure);
            check_work(top, w, memory_cost(w, e.figure), text_cost(w, e.figure));
        }
        const std::string_view name = kind_name(*spec);
        top.reject_unknown(fmt::format("{} {} experiment", name[0] == 'a' ? "an" : "a", name));
        e.spec = std::move(*spec);
    }
    diag.sort_by_position();
    diag.throw_if_any();
    return e;
}

}  // namespace

const KeyTable<FigureSettings>& FigureSettings::keys() {
    using S = FigureSettings;
    static const std::string kinds = [] {
        std::vector<std::string> quoted;
        for (const auto& k : kind_names()) quoted.push_back("`" + k + "`");
        return fmt::format("{}", fmt::join(quoted, ", "));
    }();
    static const KeyTable<S> table{
        {"kind", {}, Bounds::any(), kinds, "text", "(required)"},
        {"title", &S::title, Bounds::any(), "drawn above the panels"},
        {"caption", &S::caption, Bounds::any(),
         "set below the figure on its page of the report (`--paper`)"},
        {"author", &S::author, Bounds::any(), "PDF metadata"},
        {"size",
         {},
         Bounds::any(),
         "each 1 to 40 inches; at most 16384 pixels per side at `dpi`",
         "`[width_in, height_in]`",
         "per kind, below"},
        {"dpi", &S::dpi, Bounds::closed(30, 600)},
        {"style",
         {},
         Bounds::any(),
         "a style sheet file, relative to the experiment file's directory; it must exist",
         "path",
         "none"},
        {"tolerance", &S::tolerance, Bounds::above_up_to(0, 1),
         "the pass/fail threshold of numerical checks (series against RK4; for `spacecraft`, "
         "the largest \\|analytic − RK4\\| Fourier coefficient over the largest coefficient)"},
        {"layout_accept",
         {},
         Bounds::any(),
         "1 to 16 layout faults the figure keeps on purpose, each "
         "`{rule: overlap \\| on_data \\| off_canvas \\| sparse, text: 'as the warning quotes it', "
         "reason: '...'}`",
         "list",
         "none"},
    };
    return table;
}

Experiment load_experiment(const fs::path& file) {
    if (file.native() != stdin_file)
        return parse_experiment(read_yaml_text(file, experiment_yaml), file);
    Experiment e = parse_experiment(read_yaml_stdin(std::string(stdin_name), experiment_yaml),
                                    fs::path(stdin_name));
    e.name = "stdin";
    return e;
}

bool from_stdin(const Experiment& e) { return e.file.native() == stdin_name; }

Experiment parse_experiment(std::string_view text, const fs::path& file) {
    Experiment e = experiment_from_yaml(parse_yaml(text, file.string(), experiment_yaml), file);
    e.text = std::string(text);
    e.sha256 = sha256_hex(text);
    return e;
}

}  // namespace quartic::report
