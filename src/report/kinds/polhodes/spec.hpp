// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: polhodes (docs/design.md §2, "Polhodes"): the sphere |L| = const in the body frame
// of a torque-free body, cut by its energy ellipsoids: each polhode is the body's own L(t)
// over one period from the spectral ω(t) (core/polhode.hpp), a tube in the colour of the
// axis it circles (the axis whose component carries the DC term: red axis 1, blue axis 3,
// as in Fig. 2), the separatrix E = L²/(2 I2) through ±axis 2 in black, chosen bodies'
// curves thicker with their direction of travel; one to three camera views and an
// optional 2D panel of the same curves projected on a principal plane.
#include <string>
#include <string_view>
#include <vector>

#include "core/polhode.hpp"
#include "core/rigid_body.hpp"
#include "render3d/camera.hpp"
#include "report/diagnostics.hpp"
#include "report/figures/view_label.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

// A body drawn thicker: the paper's normalized form (C1, T: Fig. 2's columns) or ω(0).
struct PolhodeBody {
    std::string label;
    core::Vec3 omega0{};
    double C1 = 0, T = 0;  // the normalized form, when given (T = 0: omega given)
    Position position;
};

struct PolhodeView {
    double azimuth = 35;    // degrees about axis 3 from axis 1
    double elevation = 25;  // degrees above the 1-2 plane
    friend bool operator==(const PolhodeView&, const PolhodeView&) = default;
};

enum class PolhodeProjection { none, p12, p13, p23 };
std::string_view to_string(PolhodeProjection p);  // "none", "1-2", "1-3", "2-3"

struct PolhodesSpec {
    static constexpr std::string_view name = "polhodes";
    static constexpr FigureSize default_size{10, 4.6};
    static const KeyTable<PolhodesSpec>& keys();

    core::Vec3 moments{8, 5, 3};
    int count = 8;                    // energy levels evenly spaced in (L²/(2 I1), L²/(2 I3))
    std::vector<double> deltas;       // or these distances δ = 2 I2 E/L² - 1 (non-empty: used)
    std::vector<PolhodeBody> bodies;  // 0..3, drawn thicker
    std::vector<PolhodeView> views{PolhodeView{}};  // 1..3
    PolhodeProjection projection = PolhodeProjection::none;
    int samples = 400;  // points per curve
};

void read_spec(MapReader& top, PolhodesSpec& spec);
Work work(const PolhodesSpec& spec, const FigureSettings& figure);

enum class PolhodeRole { level, separatrix, body };
std::string_view to_string(PolhodeRole r);  // "level", "separatrix", "body"

// A curve drawn: its polhode and what it is.
struct PolhodeCurve {
    core::Polhode p;
    PolhodeRole role = PolhodeRole::level;
    std::string label;  // bodies: as given, else "body N"
    int index = 0;      // bodies: 0, 1, 2
};

struct PolhodesResult {
    // The levels (each about +axis and −axis), the bodies, then the separatrix's two
    // circles: drawn in this order, the separatrix over the bodies beside it.
    std::vector<PolhodeCurve> curves;
    core::PolhodeRange range;               // of δ
    std::vector<render3d::Camera> cameras;  // one a view
    // lay_out: each view's axis labels, at the projected tips, that the drawn layout has
    // room for.
    std::vector<std::vector<detail::ViewLabel>> labels;
};

PolhodesResult compute(const Experiment& e, const PolhodesSpec& spec);
void lay_out(const Experiment& e, const PolhodesSpec& spec, PolhodesResult& r,
             const plot::Style& style);
Json figure_data(const Experiment& e, const PolhodesSpec& spec, const PolhodesResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const PolhodesSpec& spec,
                                   const PolhodesResult& r);
plot::Figure draw(const Experiment& e, const PolhodesSpec& spec, const PolhodesResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
