// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test helpers: scratch files, running poppler's tools, decoding PNGs with Cairo's reader
// (independent of our libpng writer).
#include <cairo.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace plot_test {

// A fresh directory under the system temp dir, removed at scope exit.
struct ScratchDir {
    std::filesystem::path path;
    ScratchDir() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "plot-test-XXXXXX").string();
        path = ::mkdtemp(pattern.data());
    }
    ~ScratchDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

inline void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// stdout of a shell command.
inline std::string run(const std::string& command) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
    std::string out;
    std::array<char, 4096> buf;
    while (pipe && std::fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
    return out;
}

// Width and height from the IHDR chunk (bytes 16..23, big-endian).
inline std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& png) {
    auto be32 = [&](std::size_t at) {
        return (std::uint32_t(std::uint8_t(png[at])) << 24) |
               (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
               (std::uint32_t(std::uint8_t(png[at + 2])) << 8) |
               std::uint32_t(std::uint8_t(png[at + 3]));
    };
    return {be32(16), be32(20)};
}

// A PNG decoded by Cairo (cairo_image_surface_create_from_png).
class Decoded {
public:
    explicit Decoded(const std::string& path)
        : s_(cairo_image_surface_create_from_png(path.c_str())) {}
    ~Decoded() { cairo_surface_destroy(s_); }
    Decoded(const Decoded&) = delete;
    Decoded& operator=(const Decoded&) = delete;
    bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
    int width() const { return cairo_image_surface_get_width(s_); }
    int height() const { return cairo_image_surface_get_height(s_); }
    std::uint32_t at(int x, int y) const {
        const unsigned char* row =
            cairo_image_surface_get_data(s_) + std::size_t(y) * cairo_image_surface_get_stride(s_);
        return reinterpret_cast<const std::uint32_t*>(row)[x];
    }

private:
    cairo_surface_t* s_;
};

inline int red(std::uint32_t p) { return (p >> 16) & 0xff; }
inline int green(std::uint32_t p) { return (p >> 8) & 0xff; }
inline int blue(std::uint32_t p) { return p & 0xff; }
inline bool is_white(std::uint32_t p) { return (p & 0xffffff) == 0xffffff; }

}  // namespace plot_test
