// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a figure builder hands back: the plot model to render, the numbers it drew (the
// NAME.json file) and its validation metrics (the first page of reports/paper.pdf).
// Builders turn core results into plot models; they neither render nor write files.
#include <functional>
#include <vector>

#include "plot/figure.hpp"
#include "report/json.hpp"
#include "report/metric.hpp"

namespace quartic::report {

struct BuiltFigure {
    plot::Figure figure;
    Json data = Json::object();  // NAME.json: parameters, coefficients, error metrics
    std::vector<Metric> metrics;
    // Frame k (0 .. frames - 1) of the animation the experiment asks for, drawn from the
    // same result (kinds/animation.hpp); empty when it asks for none. Any thread may call
    // it, and a frame depends on k alone.
    std::function<plot::Figure(int k)> animation;
};

}  // namespace quartic::report
