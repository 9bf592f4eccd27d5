#include "report/sha256.hpp"

#include <glib.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>

namespace quartic::report {

std::string sha256_hex(std::string_view bytes) {
    const std::unique_ptr<gchar, decltype(&g_free)> hex(
        g_compute_checksum_for_data(G_CHECKSUM_SHA256,
                                    reinterpret_cast<const guchar*>(bytes.data()), bytes.size()),
        g_free);
    return hex ? std::string(hex.get()) : std::string();
}

std::string file_sha256(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw std::runtime_error("cannot read " + file.string());
    return sha256_hex(bytes);
}

}  // namespace quartic::report
