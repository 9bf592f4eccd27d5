#pragma once
// What a figure builder hands back: the plot model to render, the numbers it drew (the
// NAME.json file) and its validation metrics (the first page of reports/paper.pdf).
// Builders turn core results into plot models; they neither render nor write files.
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "report/json.hpp"

namespace quartic::report {

// One line of the report's validation table: a measured disagreement against the
// tolerance the experiment states.
struct Metric {
    std::string name;      // what was compared, e.g. "(+1, −1), ε = −0.25: spectral − RK4"
    double value = 0;      // the measured maximum |difference| (or relative difference)
    double tolerance = 0;  // from the experiment (FigureSettings::tolerance)
    double energy_drift = 0;  // the RK4 reference's energy drift beside it (0 if none)
    bool passed() const { return value <= tolerance; }
};

struct BuiltFigure {
    plot::Figure figure;
    Json data = Json::object();  // NAME.json: parameters, coefficients, error metrics
    std::vector<Metric> metrics;
};

}  // namespace quartic::report
