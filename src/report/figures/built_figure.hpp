// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a figure builder hands back: the plot model to render, the numbers it drew (the
// NAME.json file) and its validation metrics (the first page of reports/paper.pdf).
// Builders turn core results into plot models; they neither render nor write files.
#include <vector>

#include "plot/figure.hpp"
#include "report/json.hpp"
#include "report/metric.hpp"

namespace quartic::report {

struct BuiltFigure {
    plot::Figure figure;
    Json data = Json::object();  // NAME.json: parameters, coefficients, error metrics
    std::vector<Metric> metrics;
};

}  // namespace quartic::report
