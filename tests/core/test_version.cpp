// SPDX-License-Identifier: BSD-3-Clause
// The headers a consumer includes (docs/design.md §1, "Installed files"): the umbrella
// <quartic/quartic.hpp> compiles on its own, and <quartic/version.hpp> carries the
// project's version (CMakeLists.txt), as QUARTIC_PROJECT_VERSION gives it here.
#include <catch2/catch.hpp>

#include <string>

#include <quartic/quartic.hpp>

TEST_CASE("version: <quartic/version.hpp> is the project's version", "[version]") {
    CHECK(std::string(QUARTIC_VERSION_STRING) == QUARTIC_PROJECT_VERSION);
    CHECK(std::to_string(QUARTIC_VERSION_MAJOR) + "." + std::to_string(QUARTIC_VERSION_MINOR) +
              "." + std::to_string(QUARTIC_VERSION_PATCH) ==
          QUARTIC_PROJECT_VERSION);
    CHECK(QUARTIC_VERSION ==
          QUARTIC_VERSION_MAJOR * 10000 + QUARTIC_VERSION_MINOR * 100 + QUARTIC_VERSION_PATCH);
}

TEST_CASE("umbrella: <quartic/quartic.hpp> alone declares what a consumer uses", "[version]") {
    namespace core = quartic::core;
    const core::SpectralParams p = core::spectral_params({0.3, -2.1}, -1);
    CHECK(core::harmonics(p).size() > 1);
    CHECK(core::tau_star(p) > 0);
    CHECK_THROWS_AS(core::linear_grid(0, 1, -1), core::DomainError);
}
