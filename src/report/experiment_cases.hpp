#pragma once
// The kinds whose experiments list cases (validation, separatrix), read and checked
// against the physics. Internal to the experiment loader.
#include "report/experiment.hpp"
#include "report/schema.hpp"

namespace quartic::report::detail {

// The limits shared by several kinds (templates/SCHEMA.md).
inline const Bounds samples_bounds = Bounds::closed(2, 100000);
inline const Bounds markers_bounds = Bounds::closed(0, 10000);
inline const Bounds dt_bounds = Bounds::closed(1e-6, 0.1);

// A [min, max] range with min < max; a count (integer) within b.
Interval read_interval(MapReader& top, std::string_view key, Interval fallback);
int read_count(MapReader& top, std::string_view key, int fallback, const Bounds& b);

ValidationSpec read_validation(MapReader& top);
SeparatrixSpec read_separatrix(MapReader& top);

}  // namespace quartic::report::detail
