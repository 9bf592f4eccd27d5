// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One experiment's still figure in memory (docs/design.md §3, "The Python module"): the
// PNG, PDF and SVG bytes and the JSON that `quartic-report run` writes for it, byte for
// byte, and the PNG's pixels, nothing written to disk.
//
//   const Figure f = figure({.file = "figures/validation-oscillatory.yaml"});
//   const std::string png = f.png();  // the bytes of validation-oscillatory.png
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "report/json.hpp"

namespace quartic::report {
struct Rendered;
}  // namespace quartic::report

namespace quartic::api {

// An experiment file, or its text: `file` then names it in diagnostics and in the outputs'
// provenance (NAME.png), anchors a relative style sheet, and is not read.
struct FigureSource {
    std::filesystem::path file;
    std::optional<std::string> text;
};

// The pixels of the PNG: 4 bytes a pixel R, G, B, A (straight alpha), rows top to bottom.
struct Rgba {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;
};

class Figure {
public:
    explicit Figure(std::shared_ptr<const report::Rendered> rendered);

    std::string name() const;  // NAME of NAME.png
    std::string kind() const;
    // Each rendered on every call (any thread, at once too).
    std::string png() const;
    std::string pdf() const;
    std::string svg() const;
    std::string json() const;       // NAME.json
    report::Json document() const;  // NAME.json's document (json() is its text)
    Rgba rgba() const;

private:
    std::shared_ptr<const report::Rendered> rendered_;
};

// Loads, checks and builds the figure: what `run` refuses is thrown as InputProblems (one
// diagnostic a line, FILE:LINE:COL; report::build_or_refuse), any other failure as
// std::runtime_error naming the file.
Figure figure(const FigureSource& source);

}  // namespace quartic::api
