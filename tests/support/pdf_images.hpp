// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The images a PDF embeds, as poppler's `pdfimages -list` lists them (soft masks left out).
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"

namespace quartic::test {

struct PdfImage {
    int width = 0, height = 0;
    int x_ppi = 0;  // at the size the page draws it
};

// Empty when pdfimages fails. Its columns: page num type width height color comp bpc enc
// interp object ID x-ppi y-ppi size ratio.
inline std::vector<PdfImage> pdf_images(const std::string& path) {
    const CommandResult listed = run_command("pdfimages -list '" + path + "'");
    std::vector<PdfImage> images;
    if (listed.exit_code != 0) return images;
    std::istringstream lines(listed.output);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream fields(line);
        std::vector<std::string> f;
        for (std::string w; fields >> w;) f.push_back(w);
        if (f.size() > 13 && f[2] == "image")
            images.push_back({std::stoi(f[3]), std::stoi(f[4]), std::stoi(f[12])});
    }
    return images;
}

}  // namespace quartic::test
