// SPDX-License-Identifier: BSD-3-Clause
#include "api/figure.hpp"

#include <optional>
#include <utility>

#include "api/arguments.hpp"
#include "report/diagnostics.hpp"
#include "report/run.hpp"

namespace quartic::api {

namespace {

// The experiment as run reads it, with every problem in run's words.
report::Experiment load(const FigureSource& source) {
    try {
        return source.text ? report::parse_experiment(*source.text, source.file)
                           : report::load_experiment(source.file);
    } catch (const report::InputError& e) {
        throw InputProblems(e.what());
    }
}

}  // namespace

Figure::Figure(std::shared_ptr<const report::Rendered> rendered) : rendered_(std::move(rendered)) {}

std::string Figure::name() const { return rendered_->experiment.name; }
std::string Figure::kind() const { return std::string(rendered_->experiment.kind()); }
// Each file alone: no JSON, none of the animations the experiment asks for.
std::string Figure::png() const { return report::render_png(*rendered_).bytes; }
std::string Figure::pdf() const { return report::render_pdf(*rendered_).bytes; }
std::string Figure::svg() const { return report::render_svg(*rendered_).bytes; }
std::string Figure::json() const { return report::figure_json(*rendered_); }
report::Json Figure::document() const { return report::figure_document(*rendered_); }

// The PNG's pixels (report::png_pixels).
Rgba Figure::rgba() const {
    report::Pixels pixels = report::png_pixels(*rendered_);
    return {pixels.width, pixels.height, std::move(pixels.rgba)};
}

Figure figure(const FigureSource& source) {
    const report::Experiment e = load(source);
    std::string problems;
    std::optional<report::Rendered> built = report::build_or_refuse(e, problems);
    if (!built) throw InputProblems(problems);
    return Figure(std::make_shared<const report::Rendered>(std::move(*built)));
}

}  // namespace quartic::api
