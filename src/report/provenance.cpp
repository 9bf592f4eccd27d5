// SPDX-License-Identifier: BSD-3-Clause
#include "report/provenance.hpp"

#include <fmt/format.h>

namespace quartic::report {
namespace {

// The other two iTXt keywords (PNG's own "Software", then ours).
constexpr const char* key_software = "Software";
constexpr const char* key_file = "quartic-report experiment file";

std::string file_name(const Experiment& e) { return e.file.filename().string(); }

}  // namespace

std::string_view program_version() { return QUARTIC_REPORT_VERSION; }

std::vector<plot::PngText> png_provenance(const Experiment& e) {
    return {{key_software, fmt::format("quartic-report {}", program_version())},
            {key_file, file_name(e)},
            {std::string(png_key_sha256), e.sha256},
            {std::string(png_key_text), e.text}};
}

Json json_provenance(const Experiment& e) {
    return Json::object({{"version", std::string(program_version())},
                         {"file", file_name(e)},
                         {"sha256", e.sha256},
                         {"experiment", e.text}});
}

std::string provenance_line(const Experiment& e) {
    return fmt::format("experiment {}, SHA-256 {}", file_name(e), e.sha256);
}

}  // namespace quartic::report
