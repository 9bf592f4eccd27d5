// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The HTML page of a run (`run --html FILE.html`, `make reports` → reports/index.html):
// one self-contained page showing everything the run made, for a CI artefact or a static
// site (docs/design.md §3, "The HTML page"). No script, no web font, no network: the CSS
// is inline, images, videos and links are relative to the page, so the folder can be
// moved or opened from file://. At the top the validation table of the report PDF
// (failures first, marked in words as well as colour); then each figure in the run's
// order: title, the PNG (alt text from title and caption), caption, links to its files
// and experiment, an HTML5 video of the MP4 with the GIF as fallback for an animation; at
// the foot the program version and each experiment's SHA-256. Byte-identical on rerun.
#include <filesystem>
#include <string>
#include <vector>

#include "report/pipeline.hpp"

namespace quartic::report {

// One figure of the run with the files written for it (render_outputs' names, in
// `dir`) and the SHA-256 of its experiment file's bytes.
struct PageFigure {
    const Rendered* rendered = nullptr;
    std::vector<std::string> files;
    std::string experiment_sha256;
};

struct PageSettings {
    std::string version;        // the program's
    std::filesystem::path dir;  // where the figures' files were written
};

// The page for `page_file` (links are relative to its directory).
std::string report_html(const std::vector<PageFigure>& figures,
                        const std::filesystem::path& page_file, const PageSettings& settings);

}  // namespace quartic::report
