// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The potential of a validation or separatrix case: backbone signs {sigma, gamma}
// (eq:quartic_backbone) or physical coefficients {c4, c2} (eq:quartic_physical).
#include <optional>
#include <string>

#include "core/taxonomy.hpp"
#include "report/map_reader.hpp"

namespace quartic::report::detail {

struct CaseQuartic {
    core::Quartic quartic;
    bool backbone = false;
};

// Exactly one of the two pairs; nullopt after reporting.
std::optional<CaseQuartic> read_quartic(MapReader& r, const std::string& owner);

// "(+1,-1)", as messages write an archetype.
std::string archetype_name(core::Archetype a);

}  // namespace quartic::report::detail
