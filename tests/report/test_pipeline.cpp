// SPDX-License-Identifier: BSD-3-Clause
// report/pipeline.hpp: a figure's files as output jobs.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "report/experiment.hpp"
#include "report/kinds/registry.hpp"
#include "report/pipeline.hpp"

using namespace quartic::report;

TEST_CASE("output jobs: exactly the PNG's says it draws a raster, in the files' order",
          "[pipeline]") {
    Experiment e;
    e.name = "arch";
    e.spec = *default_spec("archetypes");
    const Rendered r = build_experiment(e);
    Formats formats;  // PNG and PDF
    formats.svg = true;
    const std::vector<OutputJob> jobs = output_jobs(r, formats);
    std::vector<std::string> names;
    std::vector<bool> rasters;
    for (const OutputJob& job : jobs) {
        for (const OutputFile& f : job.render()) names.push_back(f.name);
        rasters.push_back(job.draws_raster);
    }
    CHECK(names == std::vector<std::string>{"arch.png", "arch.pdf", "arch.svg", "arch.json"});
    CHECK(rasters == std::vector<bool>{true, false, false, false});
}

TEST_CASE("output jobs: an animation's job draws rasters too, so a run draws one at a time",
          "[pipeline]") {
    // Its frame workers fill the cores and share the GL contexts kept for its frames
    // (docs/design.md §4): two animations side by side would contend for both.
    const Experiment e = parse_experiment(
        "kind: attitude\nframes: 2\nanimation: [gif]\nanimation_frames: 2\n"
        "bodies:\n  - label: T\n    t_handle:\n"
        "      handle: {mass: 0.1, radius: 0.01, length: 0.1}\n"
        "      shaft: {mass: 0.1, radius: 0.01, length: 0.06}\n"
        "    omega: [5, 0.01, 0.01]\n",
        "anim.yaml");
    const Rendered r = build_experiment(e);
    const std::vector<OutputJob> jobs = output_jobs(r, Formats{});
    std::vector<bool> rasters;
    for (const OutputJob& job : jobs) rasters.push_back(job.draws_raster);
    // PNG, PDF, JSON, then the animation.
    CHECK(rasters == std::vector<bool>{true, false, false, true});
}
