#pragma once
// What every output says of how it was made (docs/design.md §3, "Provenance"): the
// program's version, the experiment file's name (without its directory, so the bytes do
// not depend on where it was run from), its SHA-256 and, in PNG and JSON, its whole text,
// from which `quartic-report recipe` gives the experiment back.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "plot/png.hpp"
#include "report/experiment.hpp"
#include "report/json.hpp"

namespace quartic::report {

// The CMake project version, e.g. "0.1.0".
std::string_view program_version();

// PNG iTXt chunks: Software, and the experiment's file name, SHA-256 and text.
std::vector<plot::PngText> png_provenance(const Experiment& e);

// The JSON member "provenance": {version, file, sha256, experiment}.
Json json_provenance(const Experiment& e);

// One line for PDF and SVG metadata: "experiment NAME.yaml, SHA-256 HEX".
std::string provenance_line(const Experiment& e);

// The experiment text carried by a PNG or JSON file written by `run`. Throws
// std::invalid_argument saying what is wrong: not a PNG or JSON of ours, cut short, or
// without a recipe.
std::string recipe_of(const std::filesystem::path& file);

}  // namespace quartic::report
