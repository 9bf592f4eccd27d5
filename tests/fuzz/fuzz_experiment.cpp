// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: one experiment file from bytes through loading and validation
// (parse_experiment, docs/design.md §1 step 1), then, when it asks for no more work than
// its kind's defaults, its figure built without rendering, as `check` does (step 2).
// "No more work" is both: every scalar that scales it at most its default, and the RK4
// steps the kind estimates (kinds/work.hpp) at most the default spec's, which also bounds
// lists such as resonance's `rk4` drive frequencies (twelve references took 80 s under
// the sanitizers, 1.4 s of CPU in a release build).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <variant>

#include "core/error.hpp"
#include "report/experiment.hpp"
#include "report/kinds/registry.hpp"
#include "report/pipeline.hpp"

namespace {

// The keys whose values scale a build's work (samples, RK4 steps, spans, ...) are at most
// their defaults, and the RK4 step is the core's choice. Larger ones are valid but cost
// up to minutes (dt 1e-6 over 100 periods), which the fuzzer would report as hangs.
template <class S>
bool within_defaults(const S& s) {
    const S d{};
    bool ok = true;
#define QUARTIC_AT_MOST_DEFAULT(member)                                             \
    if constexpr (requires { requires std::is_arithmetic_v<decltype(S::member)>; }) \
        ok = ok && s.member <= d.member;
    QUARTIC_AT_MOST_DEFAULT(samples)
    QUARTIC_AT_MOST_DEFAULT(markers)
    QUARTIC_AT_MOST_DEFAULT(periods)
    QUARTIC_AT_MOST_DEFAULT(t_end)
    QUARTIC_AT_MOST_DEFAULT(sweep)
    QUARTIC_AT_MOST_DEFAULT(fourier_samples)
    QUARTIC_AT_MOST_DEFAULT(rk4_steps)
    QUARTIC_AT_MOST_DEFAULT(max_harmonic)
    QUARTIC_AT_MOST_DEFAULT(frames)
#undef QUARTIC_AT_MOST_DEFAULT
    if constexpr (requires { s.dt.has_value(); }) ok = ok && !s.dt;
    return ok;
}

bool within_default_work(const quartic::report::Experiment& e) {
    using quartic::report::estimate_work;
    const auto d = quartic::report::default_spec(e.kind());
    return d && estimate_work(e.spec, e.figure).rk4_steps.value <=
                    estimate_work(*d, e.figure).rk4_steps.value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace quartic;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const report::Experiment e = report::parse_experiment(text, QUARTIC_FUZZ_FILE);
        if (std::visit([](const auto& spec) { return within_defaults(spec); }, e.spec) &&
            within_default_work(e))
            (void)report::build_experiment(e);
    } catch (const report::InputError&) {  // bad input, refused with its diagnostics
    } catch (const core::DomainError&) {   // a physics refusal `check` reports as bad input
    }
    return 0;  // anything else escapes: an internal error on user input is a finding
}
