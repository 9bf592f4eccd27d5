// SPDX-License-Identifier: BSD-3-Clause
// 3D views in a 2D figure (view3d.hpp).
#include "report/figures/view3d.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>

#include "plot/layout.hpp"
#include "plot/raster.hpp"
#include "render3d/renderer.hpp"

namespace quartic::report::detail {
namespace {

constexpr double fov_degrees = 28;

}  // namespace

plot::Color rank_colour(int rank, const plot::Style& style) {
    return rank == 1 ? style.cycle[1] : rank == 2 ? style.cycle[2] : style.cycle[0];
}

render3d::Rgba rgba(const plot::Color& c, double alpha) { return {c.r, c.g, c.b, alpha}; }

render3d::Camera fit_orbit_camera(const std::vector<render3d::Vec3>& points, double azimuth,
                                  double elevation, double aspect, double radius) {
    // The camera's frame: forward f from the eye to the target, right u, up w.
    const double az = azimuth * std::numbers::pi / 180, el = elevation * std::numbers::pi / 180;
    const render3d::Vec3 back{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el)};
    const render3d::Vec3 f = -back;
    const render3d::Vec3 u = render3d::normalize(render3d::cross(f, {0, 0, 1}));
    const render3d::Vec3 w = render3d::cross(u, f);
    const double ty = std::tan(fov_degrees / 2 * std::numbers::pi / 180) * 0.95;
    const double tx = ty * aspect;
    // Aim at the middle of the points' extent across and up the view, then back off until
    // every point is inside: x / (d - depth) <= tx, y / (d - depth) <= ty.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : points) {
        x0 = std::min(x0, render3d::dot(p, u));
        x1 = std::max(x1, render3d::dot(p, u));
        y0 = std::min(y0, render3d::dot(p, w));
        y1 = std::max(y1, render3d::dot(p, w));
    }
    const render3d::Vec3 target = u * ((x0 + x1) / 2) + w * ((y0 + y1) / 2);
    double d = 0;
    for (const auto& p : points) {
        const render3d::Vec3 q = p - target;
        const double depth = render3d::dot(q, f);  // towards the far side
        d = std::max({d, depth + std::abs(render3d::dot(q, u)) / tx,
                      depth + std::abs(render3d::dot(q, w)) / ty});
    }
    render3d::Camera c = render3d::orbit_camera(target, d, azimuth, elevation);
    c.fov_y_degrees = fov_degrees;
    c.z_near = std::max(d - 2 * radius, 1e-3 * d);
    c.z_far = d + 2 * radius;
    return c;
}

LabelBox label_box(const AnchoredLabel& l, double x, double y, double aspect, double view_height_pt,
                   double font_pt) {
    const double hw = 0.5 * 0.62 * font_pt * l.chars / (view_height_pt * aspect);
    const double hh = 0.5 * 1.2 * font_pt / view_height_pt;
    return {x - hw, x + hw, y - hh, y + hh};
}

bool overlap(const LabelBox& a, const LabelBox& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

std::vector<ViewLabel> anchored_labels(const render3d::Camera& camera, double aspect,
                                       const std::vector<AnchoredLabel>& labels,
                                       double view_height_pt, double font_pt) {
    const double H = 1000, W = H * aspect;
    std::vector<ViewLabel> out;
    std::vector<LabelBox> placed;
    for (const AnchoredLabel& l : labels) {
        const render3d::ImagePoint p = render3d::project(camera, int(W), int(H), l.anchor);
        if (!p.in_front) continue;
        const double x = p.x / W, y = 1 - p.y / H;
        const LabelBox b = label_box(l, x, y, aspect, view_height_pt, font_pt);
        if (b.x0 < 0 || b.x1 > 1 || b.y0 < 0 || b.y1 > 1) continue;
        if (std::any_of(placed.begin(), placed.end(),
                        [&](const LabelBox& q) { return overlap(q, b); }))
            continue;
        placed.push_back(b);
        out.push_back({l.markup, l.color, x, y, l.anchor, l.chars});
    }
    return out;
}

std::vector<std::vector<ViewLabel>> laid_out_labels(const plot::Figure& unlabelled,
                                                    const std::vector<render3d::Camera>& cameras,
                                                    double aspect,
                                                    const std::vector<AnchoredLabel>& labels,
                                                    const plot::Style& style) {
    const plot::FigureLayout layout = plot::compute_layout(unlabelled);
    std::vector<std::vector<ViewLabel>> out;
    for (std::size_t v = 0; v < cameras.size(); ++v)
        out.push_back(anchored_labels(cameras[v], aspect, labels, layout.panels.at(v).box.h,
                                      style.font.annotation));
    return out;
}

Json labels_json(const std::vector<ViewLabel>& labels) {
    Json out = Json::array();
    for (const ViewLabel& l : labels)
        out.push_back(Json::object({{"markup", l.markup},
                                    {"anchor", Json::array({l.anchor.x, l.anchor.y, l.anchor.z})},
                                    {"chars", l.chars},
                                    {"x", l.x},
                                    {"y", l.y}}));
    return out;
}

Json camera_json(const render3d::Camera& c, double azimuth, double elevation, double aspect) {
    return Json::object({{"azimuth", azimuth},
                         {"elevation", elevation},
                         {"fov_y_degrees", c.fov_y_degrees},
                         {"eye", Json::array({c.eye.x, c.eye.y, c.eye.z})},
                         {"target", Json::array({c.target.x, c.target.y, c.target.z})},
                         {"up", Json::array({c.up.x, c.up.y, c.up.z})},
                         {"aspect", aspect}});
}

plot::ImageRender keeping_last(plot::ImageRender make) {
    struct Kept {
        plot::ImageRender make;
        std::mutex mutex;
        plot::Raster last;
    };
    auto kept = std::make_shared<Kept>();
    kept->make = std::move(make);
    return [kept](int w, int h) {
        const std::lock_guard lock(kept->mutex);
        if (kept->last.pixels.empty() || kept->last.width != w || kept->last.height != h)
            kept->last = kept->make(w, h);
        return kept->last;
    };
}

void draw_view(plot::Axes& ax, std::shared_ptr<const render3d::Scene> scene,
               const std::vector<ViewLabel>& labels, double aspect, const plot::Style& style,
               int samples) {
    ax.image_source(keeping_last([scene = std::move(scene), samples](int w, int h) {
        render3d::RenderOptions o;
        o.width = w;
        o.height = h;
        o.samples = samples;
        plot::Raster view;
        view.width = w;
        view.height = h;
        view.pixels = render3d::render_argb32(*scene, o);
        return view;
    }));
    ax.box_aspect = aspect;
    ax.decorations = false;
    ax.grid = false;
    ax.legend.show = false;
    ax.background = plot::rgb(0xf1f3f6);
    add_view_labels(ax, labels, style);
}

void add_view_labels(plot::Axes& ax, const std::vector<ViewLabel>& labels,
                     const plot::Style& style) {
    for (const ViewLabel& l : labels) {
        plot::Text& t = ax.text(l.x, l.y, l.markup, plot::Coords::axes);
        t.halign = plot::HAlign::center;
        t.valign = plot::VAlign::center;
        t.color = l.color;
        t.size = style.font.annotation;
    }
}

void add_view_labels(plot::Figure& fig, const std::vector<std::vector<ViewLabel>>& labels,
                     const plot::Style& style) {
    for (std::size_t v = 0; v < labels.size(); ++v)
        add_view_labels(fig.panels.at(v), labels[v], style);
}

}  // namespace quartic::report::detail
