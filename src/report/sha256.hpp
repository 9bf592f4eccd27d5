// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SHA-256 of bytes as 64 lowercase hex digits (GLib's GChecksum, which Pango brings).
#include <string>
#include <string_view>

namespace quartic::report {

std::string sha256_hex(std::string_view bytes);

}  // namespace quartic::report
