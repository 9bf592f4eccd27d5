// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rules of the layout check (layout_check.hpp) and a fault accepted on purpose: light,
// for the report layer's experiment settings.
#include <optional>
#include <string>
#include <string_view>

namespace quartic::plot {

enum class LayoutRule { overlap, on_data, off_canvas, sparse };

// "overlap", "on_data", "off_canvas", "sparse"; and back (nullopt for another name).
std::string_view rule_name(LayoutRule rule);
std::optional<LayoutRule> rule_named(std::string_view name);

// A fault the figure's author accepts: every warning of `rule` whose item is `item`.
struct LayoutAcceptance {
    LayoutRule rule = LayoutRule::on_data;
    std::string item;
};

}  // namespace quartic::plot
