#include "report/experiment.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "report/experiment_cases.hpp"
#include "report/schema.hpp"
#include "report/yaml_tree.hpp"

namespace quartic::report {

namespace fs = std::filesystem;

namespace {

constexpr std::array<ExperimentKind, 7> all_kinds{
    ExperimentKind::archetypes,   ExperimentKind::validation,   ExperimentKind::separatrix,
    ExperimentKind::wick,         ExperimentKind::spacecraft,   ExperimentKind::harmonic_map,
    ExperimentKind::flip_timing};

// The size of the reference figure of each kind (reference-figures/ at 150 dpi).
std::array<double, 2> default_size(ExperimentKind kind) {
    switch (kind) {
    case ExperimentKind::archetypes: return {10, 6};
    case ExperimentKind::validation: return {10, 6};
    case ExperimentKind::separatrix: return {6, 4};
    case ExperimentKind::wick: return {10, 5};
    case ExperimentKind::spacecraft: return {10, 4};
    case ExperimentKind::harmonic_map: return {8, 5};
    case ExperimentKind::flip_timing: return {8, 4.5};
    }
    return {10, 6};
}

constexpr int max_pixels_per_side = 16384;

std::optional<ExperimentKind> read_kind(MapReader& top) {
    std::vector<std::string> names;
    for (auto k : all_kinds) names.emplace_back(to_string(k));
    const std::string list = fmt::format("one of {}", fmt::join(names, ", "));
    const auto f = top.required("kind", list);
    if (!f) return std::nullopt;
    const auto text = read_text(*f, top.diagnostics());
    if (!text) return std::nullopt;
    for (auto k : all_kinds)
        if (*text == to_string(k)) return k;
    const auto near = closest_name(*text, names);
    const std::string hint = near ? fmt::format(" (did you mean '{}'?)", *near) : "";
    top.diagnostics().error(f->at, fmt::format("expected 'kind' to be {}, got unknown kind '{}'{}",
                                               list, *text, hint));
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

FigureSettings read_figure(MapReader& top, std::optional<ExperimentKind> kind,
                           const fs::path& directory) {
    FigureSettings s;
    s.title = top.text("title", "");
    s.caption = top.text("caption", "");
    s.author = top.text("author", "");
    const auto size = top.pair("size", default_size(kind.value_or(ExperimentKind::archetypes)),
                               {"width_in", "height_in"}, Bounds::closed(1, 40), false);
    s.width_in = size[0];
    s.height_in = size[1];
    s.dpi = detail::read_count(top, "dpi", s.dpi, Bounds::closed(30, 600));
    s.style = read_style(top, directory);
    s.tolerance = top.number("tolerance", s.tolerance, Bounds::above_up_to(0, 1));

    const double widest = std::max(s.width_in, s.height_in) * s.dpi;
    if (widest > max_pixels_per_side && top.has("size"))
        top.diagnostics().error(
            top.key_position("size"),
            fmt::format("expected at most {} pixels per side, got {} (size {} x {} in at dpi {})",
                        max_pixels_per_side, widest, s.width_in, s.height_in, s.dpi));
    return s;
}

ArchetypesSpec read_archetypes(MapReader& top) {
    ArchetypesSpec spec;
    spec.q_range = detail::read_interval(top, "q_range", spec.q_range);
    spec.v_range = detail::read_interval(top, "v_range", spec.v_range);
    spec.samples = detail::read_count(top, "samples", spec.samples, detail::samples_bounds);
    return spec;
}

WickSpec read_wick(MapReader& top) {
    WickSpec spec;
    spec.t_range = detail::read_interval(top, "t_range", spec.t_range);
    spec.y_range = detail::read_interval(top, "y_range", spec.y_range);
    spec.energy = top.number("energy", spec.energy, Bounds::above_up_to(0, 1e6));
    spec.samples = detail::read_count(top, "samples", spec.samples, detail::samples_bounds);
    spec.markers = detail::read_count(top, "markers", spec.markers, detail::markers_bounds);
    return spec;
}

ExperimentSpec read_spec(ExperimentKind kind, MapReader& top) {
    switch (kind) {
    case ExperimentKind::archetypes: return read_archetypes(top);
    case ExperimentKind::validation: return detail::read_validation(top);
    case ExperimentKind::separatrix: return detail::read_separatrix(top);
    case ExperimentKind::wick: return read_wick(top);
    case ExperimentKind::spacecraft: return detail::read_spacecraft(top);
    case ExperimentKind::harmonic_map: return detail::read_harmonic_map(top);
    case ExperimentKind::flip_timing: return detail::read_flip_timing(top);
    }
    return ArchetypesSpec{};
}

const YamlReadOptions experiment_yaml{std::uintmax_t{1} << 20, 64, 20,
                                      "a mapping with 'kind'"};

}  // namespace

namespace detail {

Interval read_interval(MapReader& top, std::string_view key, Interval fallback) {
    const auto v = top.pair(key, {fallback.lo, fallback.hi}, {"min", "max"}, Bounds::any(), true);
    return {v[0], v[1]};
}

int read_count(MapReader& top, std::string_view key, int fallback, const Bounds& b) {
    return static_cast<int>(top.integer(key, fallback, b));
}

bool read_flag(MapReader& r, std::string_view key, bool fallback) {
    const auto f = r.field(key);
    if (!f) return fallback;
    if (!f->node->is_scalar() || scalar_kind(*f->node) != ScalarKind::boolean) {
        r.diagnostics().error(f->at, fmt::format("expected {} to be true or false, got {}",
                                                 f->subject, describe(*f->node)));
        return fallback;
    }
    return f->node->text[0] == 't' || f->node->text[0] == 'T';
}

std::optional<core::Vec3> read_vec3(MapReader& r, std::string_view key,
                                    const std::vector<std::string>& names, const Bounds& b) {
    const auto f = r.field(key);
    if (!f) return std::nullopt;
    const auto v = read_numbers(*f, names, b, false, r.diagnostics());
    if (!v) return std::nullopt;
    return core::Vec3{(*v)[0], (*v)[1], (*v)[2]};
}

std::optional<core::Vec3> read_moments(MapReader& r, std::string_view key, bool sorted) {
    const auto I = read_vec3(r, key, {"I1", "I2", "I3"}, Bounds::above(0));
    if (I && sorted && !((*I)[0] > (*I)[1] && (*I)[1] > (*I)[2])) {
        const auto f = r.field(key);
        r.diagnostics().error(
            f->at, fmt::format("expected {} to be decreasing [I1 > I2 > I3] (the principal order "
                               "of the normalized form), got [{}, {}, {}]",
                               f->subject, (*I)[0], (*I)[1], (*I)[2]));
        return std::nullopt;
    }
    return I;
}

std::optional<std::string> read_choice(MapReader& r, std::string_view key,
                                       const std::vector<std::string>& names, bool required) {
    const std::string list = fmt::format("one of {}", fmt::join(names, ", "));
    const auto f = required ? r.required(key, list) : r.field(key);
    if (!f) return std::nullopt;
    const auto text = read_text(*f, r.diagnostics());
    if (!text) return std::nullopt;
    if (std::find(names.begin(), names.end(), *text) != names.end()) return text;
    const auto near = closest_name(*text, names);
    r.diagnostics().error(f->at, fmt::format("expected {} to be {}, got '{}'{}", f->subject, list,
                                             *text,
                                             near ? fmt::format(" (did you mean '{}'?)", *near) : ""));
    return std::nullopt;
}

}  // namespace detail

std::string_view to_string(ExperimentKind kind) {
    switch (kind) {
    case ExperimentKind::archetypes: return "archetypes";
    case ExperimentKind::validation: return "validation";
    case ExperimentKind::separatrix: return "separatrix";
    case ExperimentKind::wick: return "wick";
    case ExperimentKind::spacecraft: return "spacecraft";
    case ExperimentKind::harmonic_map: return "harmonic_map";
    case ExperimentKind::flip_timing: return "flip_timing";
    }
    return "?";
}

Experiment experiment_from_yaml(const YamlNode& root, const fs::path& file) {
    Diagnostics diag(file.string(), experiment_yaml.max_errors);
    if (!root.is_mapping()) {
        diag.error(root.position,
                   fmt::format("expected {}, got {}", experiment_yaml.expected_root, describe(root)));
        diag.throw_if_any();
    }
    Experiment e;
    e.file = file;
    e.name = file.stem().string();
    e.directory = file.has_parent_path() ? file.parent_path() : fs::path(".");

    MapReader top(root, diag);
    const auto kind = read_kind(top);
    e.figure = read_figure(top, kind, e.directory);
    if (kind) {
        e.kind = *kind;
        e.spec = read_spec(*kind, top);
        const std::string_view name = to_string(*kind);
        top.reject_unknown(fmt::format("{} {} experiment", name[0] == 'a' ? "an" : "a", name));
    }
    diag.sort_by_position();
    diag.throw_if_any();
    return e;
}

Experiment load_experiment(const fs::path& file) {
    return experiment_from_yaml(read_yaml_file(file, experiment_yaml), file);
}

}  // namespace quartic::report
