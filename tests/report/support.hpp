#pragma once
// Helpers of the report tests: a temporary directory for generated inputs, and how
// Catch prints a Position.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "report/diagnostics.hpp"

namespace Catch {
template <>
struct StringMaker<quartic::report::Position> {
    static std::string convert(const quartic::report::Position& p) {
        return std::to_string(p.line) + ":" + std::to_string(p.column);
    }
};
}  // namespace Catch

namespace quartic::report::test {

// A fresh directory under the system's temporary directory, removed with its contents
// at the end of the test: where the huge bad inputs are generated.
class TempDir {
public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "quartic-report-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

    std::filesystem::path write(const std::string& name, std::string_view text) const {
        const auto file = path_ / name;
        std::ofstream out(file, std::ios::binary);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        return file;
    }

private:
    std::filesystem::path path_;
};

}  // namespace quartic::report::test
