// SPDX-License-Identifier: BSD-3-Clause
#include "report/kinds/archetypes/spec.hpp"

namespace quartic::report {

const KeyTable<ArchetypesSpec>& ArchetypesSpec::keys() {
    static const KeyTable<ArchetypesSpec> table{
        {"q_range", &ArchetypesSpec::q_range, Bounds::any(), "the q axis"},
        {"v_range", &ArchetypesSpec::v_range, Bounds::any(), "the vertical range of V"},
        {"samples", &ArchetypesSpec::samples, detail::samples_bounds, "points per curve"},
    };
    return table;
}

void read_spec(MapReader& top, ArchetypesSpec& spec) {
    read_keys(top, ArchetypesSpec::keys(), spec);
}

// Closed forms only.
Work work(const ArchetypesSpec&, const FigureSettings&) { return {}; }

}  // namespace quartic::report
