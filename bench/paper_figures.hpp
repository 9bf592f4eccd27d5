// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's figures in the order the benchmarks take them: the four of the figures
// issue, then Fig. 2.
#include <string>
#include <vector>

namespace quartic::bench {

inline const std::vector<std::string> paper_figures = {
    QUARTIC_FIGURES "/fig1-archetypes.yaml",       QUARTIC_FIGURES "/validation-oscillatory.yaml",
    QUARTIC_FIGURES "/validation-separatrix.yaml", QUARTIC_FIGURES "/figS1-wick.yaml",
    QUARTIC_FIGURES "/fig2-spacecraft.yaml",
};

}  // namespace quartic::bench
