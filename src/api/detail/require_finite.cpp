// SPDX-License-Identifier: BSD-3-Clause
#include "api/detail/require_finite.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace quartic::api::detail {

void require_finite(std::span<const double> row, std::string_view header) {
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (std::isfinite(row[i])) continue;
        std::string_view column = header;
        for (std::size_t c = 0; c < i; ++c) column.remove_prefix(column.find(',') + 1);
        column = column.substr(0, column.find(','));
        throw std::runtime_error(
            fmt::format("{} is {} at t = {}", column, row[i], row.empty() ? 0.0 : row[0]));
    }
}

}  // namespace quartic::api::detail
