#include "report/provenance.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "plot/error.hpp"

namespace quartic::report {
namespace {

// The iTXt keywords (PNG's own "Software", then ours).
constexpr const char* key_software = "Software";
constexpr const char* key_file = "quartic-report experiment file";
constexpr const char* key_sha256 = "quartic-report experiment SHA-256";
constexpr const char* key_text = "quartic-report experiment";

std::string file_name(const Experiment& e) { return e.file.filename().string(); }

std::string read_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::invalid_argument("expected a readable file, got none there");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string recipe_of_png(const std::string& bytes) {
    std::vector<plot::PngText> text;
    try {
        text = plot::read_png_text(bytes);
    } catch (const plot::Error& e) {
        throw std::invalid_argument(e.what());
    }
    for (const plot::PngText& t : text)
        if (t.key == key_text) return t.value;
    throw std::invalid_argument(
        "expected a PNG written by quartic-report run, got one without its experiment");
}

// The JSON of a figure is YAML too: yaml-cpp reads it back.
std::string recipe_of_json(const std::string& bytes) {
    YAML::Node doc;
    try {
        doc = YAML::Load(bytes);
    } catch (const YAML::Exception& e) {
        throw std::invalid_argument(
            fmt::format("expected the JSON of a figure, got text that does not parse ({})", e.msg));
    }
    const YAML::Node p = doc.IsMap() ? doc["provenance"] : YAML::Node();
    if (!p || !p.IsMap() || !p["experiment"] || !p["experiment"].IsScalar())
        throw std::invalid_argument(
            "expected the JSON of a figure written by quartic-report run, got one without "
            "provenance.experiment");
    return p["experiment"].as<std::string>();
}

}  // namespace

std::string_view program_version() { return QUARTIC_REPORT_VERSION; }

std::vector<plot::PngText> png_provenance(const Experiment& e) {
    return {{key_software, fmt::format("quartic-report {}", program_version())},
            {key_file, file_name(e)},
            {key_sha256, e.sha256},
            {key_text, e.text}};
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

std::string recipe_of(const std::filesystem::path& file) {
    const std::string bytes = read_bytes(file);
    if (bytes.starts_with("\x89PNG")) return recipe_of_png(bytes);
    if (bytes.starts_with("{")) return recipe_of_json(bytes);
    throw std::invalid_argument(
        "expected a PNG or JSON file written by quartic-report run, got "
        "neither");
}

}  // namespace quartic::report
