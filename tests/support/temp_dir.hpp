// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A fresh directory under the system's temporary directory, removed with its contents
// when the object goes: where tests write files. Shared by every test executable.
//
//   quartic::test::TempDir dir;
//   const auto file = dir.write("exp.yaml", "kind: wick\n");
//   run({"run", file.string(), "-o", dir.path().string()});
#include <filesystem>
#include <string>
#include <string_view>

namespace quartic::test {

class TempDir {
public:
    // Throws std::runtime_error when no directory can be made.
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    // The path of a file in the directory.
    std::string operator/(std::string_view name) const { return (path_ / name).string(); }
    // Writes `bytes` to the named file and returns its path.
    std::filesystem::path write(std::string_view name, std::string_view bytes) const;

private:
    std::filesystem::path path_;
};

// The whole content of a file ("" when it cannot be read).
std::string read_file(const std::filesystem::path& file);

}  // namespace quartic::test
