// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/quartic_case.hpp"

#include <fmt/format.h>

namespace quartic::report::detail {

namespace {
std::string signed_unit(int s) { return s > 0 ? "+1" : s < 0 ? "-1" : "0"; }
}  // namespace

std::string archetype_name(core::Archetype a) {
    return fmt::format("({},{})", signed_unit(a.sigma), signed_unit(a.gamma));
}

std::optional<CaseQuartic> read_quartic(MapReader& r, const std::string& owner) {
    const bool signs = r.has("sigma") || r.has("gamma");
    const bool physical = r.has("c4") || r.has("c2");
    if (signs == physical) {
        r.diagnostics().error(
            r.position(),
            fmt::format("expected either sigma, gamma (backbone) or c4, c2 (physical) in {}, "
                        "got {}",
                        owner, signs ? "both" : "neither"));
        return std::nullopt;
    }
    if (signs) {
        const auto sigma = r.required_sign("sigma");
        const auto gamma = r.required_sign("gamma");
        if (!sigma || !gamma) return std::nullopt;
        return CaseQuartic{core::backbone_quartic({*sigma, *gamma}), true};
    }
    const auto c4 = r.required_number("c4", Bounds::any());
    const auto c2 = r.required_number("c2", Bounds::any());
    if (!c4 || !c2) return std::nullopt;
    return CaseQuartic{core::Quartic{*c4, *c2}, false};
}

}  // namespace quartic::report::detail
