// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What every output says of how it was made (docs/design.md §3, "Provenance"): the
// program's version, the experiment file's name (without its directory, so the bytes do
// not depend on where it was run from), its SHA-256 and, in PNG and JSON, its whole text,
// from which `quartic-report recipe` gives the experiment back (report/recipe.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "plot/png.hpp"
#include "report/experiment.hpp"
#include "report/json.hpp"

namespace quartic::report {

// The iTXt keywords of the experiment's text and SHA-256 (PNG's own "Software" and the
// experiment's file name are the other two).
inline constexpr std::string_view png_key_text = "quartic-report experiment";
inline constexpr std::string_view png_key_sha256 = "quartic-report experiment SHA-256";

// The CMake project version, e.g. "0.1.0".
std::string_view program_version();

// PNG iTXt chunks: Software, and the experiment's file name, SHA-256 and text.
std::vector<plot::PngText> png_provenance(const Experiment& e);

// The JSON member "provenance": {version, file, sha256, experiment}.
Json json_provenance(const Experiment& e);

// One line for PDF and SVG metadata: "experiment NAME.yaml, SHA-256 HEX".
std::string provenance_line(const Experiment& e);

}  // namespace quartic::report
