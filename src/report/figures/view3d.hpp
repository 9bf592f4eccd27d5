// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pieces shared by the figure builders that put a 3D view (render3d) in a plot::Figure:
// the axis colours of Fig. 2, an orbit camera fitted to the points a view must show,
// labels drawn by the plot layer with Pango at the pixels render3d::project gives, and
// the view itself as an ImageSource rendered at draw time (docs/design.md §2). Used by the
// kinds that draw 3D views (kinds/attitude, polhodes, spectral_landscape).
//
//   const render3d::Camera c = fit_orbit_camera(points, 35, 20, 1.0, radius);
//   std::vector<ViewLabel> l = anchored_labels(c, 1.0, anchors, 4.2);
//   draw_view(ax, scene, l, 1.0, style);
#include <memory>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "render3d/camera.hpp"
#include "render3d/scene.hpp"
#include "report/figures/view_label.hpp"
#include "report/json.hpp"

namespace quartic::report::detail {

// The colours of Fig. 2: principal rank 1, 2, 3 -> red, green, blue of the style's cycle
// (as the spacecraft figure); L in the style's text colour.
plot::Color rank_colour(int rank, const plot::Style& style);

render3d::Rgba rgba(const plot::Color& c, double alpha = 1);

// The camera at `azimuth`, `elevation` (degrees, +z up on screen) that fits every point
// into a view of width / height `aspect` with a 5% margin: aimed at the middle of the
// points' extent across and up the view, backed off until each is inside. Perspective,
// 28° vertical; the clipping planes 2 radius before and behind the target.
render3d::Camera fit_orbit_camera(const std::vector<render3d::Vec3>& points, double azimuth,
                                  double elevation, double aspect, double radius);

// The label's box in axes fractions [x0, x1] × [y0, y1] at (x, y), for a view of
// view_height_pt points and width / height `aspect`, text of font_pt points.
struct LabelBox {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};
LabelBox label_box(const AnchoredLabel& l, double x, double y, double aspect, double view_height_pt,
                   double font_pt);
bool overlap(const LabelBox& a, const LabelBox& b);

// The labels in order, each exactly at the projection of its anchor under the camera;
// a label whose box would overlap one already placed, or leave the view, is left out.
std::vector<ViewLabel> anchored_labels(const render3d::Camera& camera, double aspect,
                                       const std::vector<AnchoredLabel>& labels,
                                       double view_height_pt, double font_pt);

// The labels of the views in panels 0 .. cameras.size() - 1 of a figure (row-major: the
// first row), each placed by anchored_labels under its camera for the height its panel
// lays out to in `unlabelled`. Labels in axes coordinates do not move the layout, so the
// figure without them, and without its scenes, lays out as the one drawn
// (docs/design.md §1, lay_out).
std::vector<std::vector<ViewLabel>> laid_out_labels(const plot::Figure& unlabelled,
                                                    const std::vector<render3d::Camera>& cameras,
                                                    double aspect,
                                                    const std::vector<AnchoredLabel>& labels,
                                                    const plot::Style& style);

// The labels as the JSON of a figure gives them: [{markup, anchor, chars, x, y}].
Json labels_json(const std::vector<ViewLabel>& labels);

// A view's camera as the JSON of a figure gives it: {azimuth, elevation, fov_y_degrees,
// eye, target, up, aspect}, the angles as asked.
Json camera_json(const render3d::Camera& c, double azimuth, double elevation, double aspect);

// An image source that keeps its last image: asked again for the same pixels (the PDF
// after the PNG, the report's page), from any thread, it gives that back without making
// it again; while one caller makes it, the others wait (docs/design.md §2).
plot::ImageRender keeping_last(plot::ImageRender make);

// A view in an axes: an ImageSource rendering the scene at the pixel size asked with
// `samples` a pixel (render3d::RenderOptions), box_aspect, no decorations, the labels as
// Text artists in axes coordinates. The render is kept (keeping_last): a figure's PDF asks
// at the PNG's dpi (make_figure), so that the view is rendered once for both. Stills take
// 4 samples; an animation's frames take `frame_samples` (docs/design.md §4).
inline constexpr int still_samples = 4, frame_samples = 2;
void draw_view(plot::Axes& ax, std::shared_ptr<const render3d::Scene> scene,
               const std::vector<ViewLabel>& labels, double aspect, const plot::Style& style,
               int samples = still_samples);

// The labels as Text artists in axes coordinates, centred at their positions, in the
// style's annotation size.
void add_view_labels(plot::Axes& ax, const std::vector<ViewLabel>& labels,
                     const plot::Style& style);

// labels[v] (laid_out_labels) added to panel v of the figure, as add_view_labels.
void add_view_labels(plot::Figure& fig, const std::vector<std::vector<ViewLabel>>& labels,
                     const plot::Style& style);

}  // namespace quartic::report::detail
