#include "report/figures/builders.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

namespace quartic::report {

BuiltFigure build_figure(const Experiment& e, const plot::Style& style) {
    return std::visit(
        [&](const auto& spec) -> BuiltFigure {
            using Spec = std::decay_t<decltype(spec)>;
            if constexpr (std::is_same_v<Spec, ArchetypesSpec>) return build_archetypes(e, spec, style);
            else if constexpr (std::is_same_v<Spec, ValidationSpec>) return build_validation(e, spec, style);
            else if constexpr (std::is_same_v<Spec, SeparatrixSpec>) return build_separatrix(e, spec, style);
            else if constexpr (std::is_same_v<Spec, WickSpec>) return build_wick(e, spec, style);
            else if constexpr (std::is_same_v<Spec, SpacecraftSpec>) return build_spacecraft(e, spec, style);
            else if constexpr (std::is_same_v<Spec, HarmonicMapSpec>) return build_harmonic_map(e, spec, style);
            else if constexpr (std::is_same_v<Spec, FlipTimingSpec>) return build_flip_timing(e, spec, style);
            else throw std::logic_error("build_figure: no builder for kind " + std::string(to_string(e.kind)));
        },
        e.spec);
}

}  // namespace quartic::report
