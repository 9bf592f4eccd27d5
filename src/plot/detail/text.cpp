// SPDX-License-Identifier: BSD-3-Clause
#include "plot/detail/text.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "plot/error.hpp"
#include "plot/style.hpp"

namespace quartic::plot::detail {

TextEngine::TextEngine(cairo_t* cr) { init(cr); }

TextEngine::TextEngine(double scale) {
    own_surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    own_cr_ = cairo_create(own_surface_);
    cairo_scale(own_cr_, scale, scale);
    init(own_cr_);
}

void TextEngine::init(cairo_t* cr) {
    context_ = pango_cairo_create_context(cr);
    pango_cairo_context_set_resolution(context_, 72);
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
    pango_cairo_context_set_font_options(context_, options);
    cairo_font_options_destroy(options);
    pango_context_set_round_glyph_positions(context_, FALSE);
}

void TextEngine::drop_layouts() {
    for (auto& [key, layout] : cache_) g_object_unref(layout);
    cache_.clear();
}

namespace {

// A thread's kept engines, by the target's surface type and device scale.
struct KeptKey {
    int surface_type;
    double xx, yy;
    friend bool operator==(const KeptKey&, const KeptKey&) = default;
};

struct KeptEngine {
    KeptKey key;
    std::unique_ptr<TextEngine> engine;
};

template <class Make>
TextEngine& kept_engine(const KeptKey& key, const Make& make) {
    thread_local std::vector<KeptEngine> kept;
    for (KeptEngine& k : kept)
        if (k.key == key) return *k.engine;
    if (kept.size() >= 8) kept.clear();  // a thread drawing at many scales keeps the last few
    kept.push_back({key, make()});
    return *kept.back().engine;
}

}  // namespace

TextEngine& TextEngine::kept(cairo_t* cr) {
    cairo_matrix_t m;
    cairo_get_matrix(cr, &m);
    return kept_engine({int(cairo_surface_get_type(cairo_get_target(cr))), m.xx, m.yy},
                       [cr] { return std::make_unique<TextEngine>(cr); })
        .trimmed();
}

TextEngine& TextEngine::kept(double scale) {
    return kept_engine({int(CAIRO_SURFACE_TYPE_IMAGE), scale, scale},
                       [scale] { return std::make_unique<TextEngine>(scale); })
        .trimmed();
}

TextEngine& TextEngine::trimmed() {
    if (cache_.size() > max_kept_layouts) drop_layouts();
    return *this;
}

TextEngine::~TextEngine() {
    drop_layouts();
    if (context_) g_object_unref(context_);
    if (own_cr_) cairo_destroy(own_cr_);
    if (own_surface_) cairo_surface_destroy(own_surface_);
}

PangoLayout* TextEngine::layout(const TextSpec& spec) {
    std::string key = fmt::format("{}|{}|{}|{}|{}", spec.family, spec.size, spec.wrap_width,
                                  static_cast<int>(spec.align), spec.markup);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;

    PangoLayout* layout = pango_layout_new(context_);
    GError* error = nullptr;
    PangoAttrList* attrs = nullptr;
    char* text = nullptr;
    if (!pango_parse_markup(spec.markup.data(), static_cast<int>(spec.markup.size()), 0, &attrs,
                            &text, nullptr, &error)) {
        std::string message = error ? error->message : "?";
        if (error) g_error_free(error);
        g_object_unref(layout);
        throw Error(fmt::format("plot: invalid Pango markup \"{}\": {}", spec.markup, message));
    }
    pango_layout_set_text(layout, text, -1);
    pango_layout_set_attributes(layout, attrs);
    g_free(text);
    pango_attr_list_unref(attrs);

    PangoFontDescription* font = pango_font_description_new();
    pango_font_description_set_family(font, std::string(spec.family).c_str());
    pango_font_description_set_size(font, static_cast<int>(std::lround(spec.size * PANGO_SCALE)));
    pango_layout_set_font_description(layout, font);
    pango_font_description_free(font);

    if (spec.wrap_width > 0) {
        pango_layout_set_width(layout, static_cast<int>(spec.wrap_width * PANGO_SCALE));
        pango_layout_set_wrap(layout, PANGO_WRAP_WORD);
    }
    static constexpr PangoAlignment alignments[] = {PANGO_ALIGN_LEFT, PANGO_ALIGN_CENTER,
                                                    PANGO_ALIGN_RIGHT};
    pango_layout_set_alignment(layout, alignments[static_cast<int>(spec.align)]);
    cache_.emplace(std::move(key), layout);
    return layout;
}

TextSize TextEngine::size_of(PangoLayout* layout) {
    PangoRectangle logical;
    pango_layout_get_extents(layout, nullptr, &logical);
    return {double(logical.width) / PANGO_SCALE, double(logical.height) / PANGO_SCALE,
            double(pango_layout_get_baseline(layout) - logical.y) / PANGO_SCALE};
}

TextSize TextEngine::measure(const TextSpec& spec) {
    if (spec.markup.empty()) return {};
    return size_of(layout(spec));
}

void TextEngine::draw(cairo_t* cr, PangoLayout* layout, double x, double y, Color color) {
    PangoRectangle logical;
    pango_layout_get_extents(layout, nullptr, &logical);
    set_source(cr, color);
    cairo_move_to(cr, x - double(logical.x) / PANGO_SCALE, y - double(logical.y) / PANGO_SCALE);
    pango_cairo_show_layout(cr, layout);
}

void TextEngine::draw_origin(cairo_t* cr, PangoLayout* layout, double x, double y, Color color) {
    set_source(cr, color);
    cairo_move_to(cr, x, y);
    pango_cairo_show_layout(cr, layout);
}

void set_source(cairo_t* cr, Color c, double alpha) {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha);
}

}  // namespace quartic::plot::detail

namespace quartic::plot {

namespace {

bool family_listed(PangoFontMap* map, const std::string& family) {
    PangoFontFamily** families = nullptr;
    int n = 0;
    pango_font_map_list_families(map, &families, &n);
    bool found = false;
    for (int i = 0; i < n && !found; ++i)
        found = g_ascii_strcasecmp(pango_font_family_get_name(families[i]), family.c_str()) == 0;
    g_free(families);
    return found;
}

// Whether the font Pango loads for the family has its own glyphs for Latin letters and
// digits (with no font installed it loads none).
bool family_has_glyphs(PangoFontMap* map, const std::string& family) {
    PangoContext* context = pango_font_map_create_context(map);
    PangoFontDescription* description = pango_font_description_new();
    pango_font_description_set_family(description, family.c_str());
    pango_font_description_set_size(description, 10 * PANGO_SCALE);
    PangoFont* font = pango_font_map_load_font(map, context, description);
    bool has = font != nullptr;
    for (const char* c = "Aaz09"; has && *c; ++c) has = pango_font_has_char(font, gunichar(*c));
    if (font) g_object_unref(font);
    pango_font_description_free(description);
    g_object_unref(context);
    return has;
}

}  // namespace

void start_loading_fonts() { (void)pango_cairo_font_map_get_default(); }

bool font_available(std::string_view family) {
    PangoFontMap* map = pango_cairo_font_map_get_default();
    const std::string wanted(family);
    return family_listed(map, wanted) && family_has_glyphs(map, wanted);
}

}  // namespace quartic::plot
