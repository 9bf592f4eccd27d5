#pragma once
// SHA-256 of bytes as 64 lowercase hex digits (GLib's GChecksum, which Pango brings).
#include <filesystem>
#include <string>
#include <string_view>

namespace quartic::report {

std::string sha256_hex(std::string_view bytes);

// Of a file's bytes; throws std::runtime_error naming the file when it cannot be read.
std::string file_sha256(const std::filesystem::path& file);

}  // namespace quartic::report
