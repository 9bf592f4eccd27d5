// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Error messages of the core layer: "function: text value text value ...", numbers with
// 17 significant digits so the offending value can be reproduced exactly.
#include <cstdio>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace quartic::core::detail {

inline void append_part(std::string& out, std::string_view text) { out += text; }

inline void append_part(std::string& out, double value) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    out += buf;
}

// DomainError("fn: part part ..."), the parts separated by spaces.
template <class... Parts>
DomainError domain_error(std::string_view fn, const Parts&... parts) {
    std::string msg(fn);
    msg += ':';
    ((msg += ' ', append_part(msg, parts)), ...);
    return DomainError(msg);
}

}  // namespace quartic::core::detail
