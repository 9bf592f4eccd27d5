// SPDX-License-Identifier: BSD-3-Clause
// The spacecraft kinds of the experiment loader (spacecraft, harmonic_map, flip_timing):
// the paper's Fig. 2 file, the defaults, both column forms and the families. The bad
// inputs for their keys are in the corpus (bad/spacecraft-*, harmonic-map-*,
// flip-timing-*), checked by test_experiment.cpp.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>

#include <cmath>

#include "core/grid.hpp"
#include "core/rigid_body.hpp"
#include "report/experiment.hpp"
#include "support.hpp"

using namespace quartic::report;
namespace fs = std::filesystem;
namespace core = quartic::core;

namespace {
const fs::path tests_dir = QUARTIC_REPORT_TESTS;
const fs::path figures_dir = fs::path(QUARTIC_TEMPLATES).parent_path() / "figures";
}  // namespace

TEST_CASE("figures/fig2-spacecraft.yaml: the paper's three normalized bodies", "[experiment]") {
    const Experiment e = load_experiment(figures_dir / "fig2-spacecraft.yaml");
    CHECK(e.kind() == "spacecraft");
    CHECK(e.figure.width_in == 10);
    CHECK(e.figure.height_in == 4);
    const auto& spec = std::get<SpacecraftSpec>(e.spec);
    REQUIRE(spec.columns.size() == 3);
    const double periods[] = {8, 16, 32};
    for (std::size_t i = 0; i < 3; ++i) {
        const SpacecraftColumn& c = spec.columns[i];
        INFO("column " << i + 1);
        CHECK(c.normalized);
        CHECK(c.C1 == 1);
        // The plateau start y(0) = (k', k, 0) with the moments (8, 5, 3), where
        // y = (ω1, -ω2/2, ω3/2): ω(0) = (k', -2k, 0) on the orbit y1² + y2² = C1, 4K(k) = T.
        CHECK(c.inertia == core::Vec3{8, 5, 3});
        CHECK(c.omega0[1] == -2 * c.k);
        CHECK(c.omega0[2] == 0);
        CHECK(c.omega0[0] > 0);
        CHECK(c.omega0[0] * c.omega0[0] + c.k * c.k == Approx(c.C1).epsilon(1e-15));
        CHECK(c.C3 == c.k * c.k);
        CHECK(4 * boost::math::ellint_1(c.k) == Approx(periods[i]).epsilon(4e-12));
        CHECK(c.T == Approx(periods[i]).epsilon(4e-12));
        CHECK(c.branch == core::Branch::c1_greater);
    }
    CHECK(spec.columns[2].label == "T = 32");
    CHECK(spec.rows == std::vector<SpacecraftRow>{SpacecraftRow::time, SpacecraftRow::spectrum});
    CHECK(spec.envelopes);
    CHECK(spec.numerical_spectrum);
    CHECK(spec.frequency_range == Interval{0, 4});
    CHECK(spec.weight_range == Interval{1e-3, 10});
    CHECK(spec.fourier_samples == 512);
    CHECK(spec.rk4_steps == 32768);
    CHECK(spec.relative_tolerance == 1e-6);
    CHECK(e.figure.tolerance == 1e-9);
}

TEST_CASE("A spacecraft file with both column forms and every key", "[experiment]") {
    const Experiment e = load_experiment(tests_dir / "good" / "spacecraft.yaml");
    const auto& spec = std::get<SpacecraftSpec>(e.spec);
    REQUIRE(spec.columns.size() == 2);
    const SpacecraftColumn& a = spec.columns[0];
    CHECK(a.normalized);
    CHECK(a.C1 == 2.25);
    CHECK(a.inertia == core::Vec3{4, 3, 2});
    CHECK(a.T == Approx(6).epsilon(1e-13));
    CHECK(a.label == "normalized");
    const SpacecraftColumn& b = spec.columns[1];
    CHECK_FALSE(b.normalized);
    CHECK(b.inertia == core::Vec3{3.0, 5.0, 2.5});
    CHECK(b.omega0 == core::Vec3{0.3, -1.2, 0.8});
    CHECK(b.T == core::TorqueFreeBody(b.inertia, b.omega0).T());
    CHECK(b.position == Position{6, 5});
    CHECK(spec.rows == std::vector<SpacecraftRow>{SpacecraftRow::spectrum});
    CHECK_FALSE(spec.envelopes);
    CHECK(spec.frequency_range == Interval{0, 6});
    CHECK(spec.weight_range == Interval{1e-4, 5});
    CHECK(spec.periods == 2);
    CHECK(spec.samples == 300);
    CHECK(spec.markers == 0);
    CHECK(spec.fourier_samples == 256);
    CHECK(spec.rk4_steps == 8192);
    CHECK(spec.relative_tolerance == 1e-5);
}

TEST_CASE("figures/harmonic-map.yaml: a moving mass across the separatrix", "[experiment]") {
    const Experiment e = load_experiment(figures_dir / "harmonic-map.yaml");
    CHECK(e.kind() == "harmonic_map");
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    const FamilySpec& f = spec.family;
    CHECK(f.sweep == core::Sweep::moving_mass);
    CHECK(f.moments == core::Vec3{3, 2, 1});
    CHECK(f.axis == 3);
    CHECK(f.mass == 0.2);
    CHECK(f.hold == core::SpinHold::momentum);
    CHECK(f.spin == core::Vec3{1, 0, 0.5});
    CHECK(f.range == Interval{0, 3});
    REQUIRE(spec.modes.size() == 2);
    CHECK(spec.modes[0].name == "panel bending");
    CHECK(spec.modes[0].axes.empty());
    CHECK(spec.modes[1].axes == std::vector<int>{1, 3});
    CHECK(spec.samples == 301);
    CHECK(spec.max_harmonic == 9);
    REQUIRE(spec.frequency_range);
    CHECK(*spec.frequency_range == Interval{0, 2});
    // The family it describes crosses the separatrix and meets the modes.
    const auto map =
        core::harmonic_map(f.family(), core::linear_grid(f.range.lo, f.range.hi, spec.samples),
                           spec.modes, {spec.max_harmonic, spec.threshold});
    CHECK(map.separatrix.size() == 1);
    CHECK(map.crossings.size() >= 2);
}

TEST_CASE("Harmonic map defaults, a rod family holding ω, and flip timing defaults",
          "[experiment]") {
    const Experiment e = load_experiment(tests_dir / "good" / "harmonic-map-rods.yaml");
    const auto& spec = std::get<HarmonicMapSpec>(e.spec);
    CHECK(spec.family.sweep == core::Sweep::rod_pair);
    CHECK(spec.family.hub_radius == 0.5);
    CHECK(spec.family.hold == core::SpinHold::omega);
    CHECK(spec.samples == 201);
    CHECK(spec.max_harmonic == 15);
    CHECK(spec.threshold == 1e-3);
    CHECK_FALSE(spec.frequency_range);
    REQUIRE(spec.modes.size() == 1);
    CHECK(spec.modes[0].name == "mode 1");
    CHECK(spec.modes[0].axes == std::vector<int>{2});
    // Rods of 0.1 from 0.5 to 2.5 on axis 1: 2 · 0.1 · (0.25 + 1 + 4/3) = 31/60 on I2, I3.
    const core::FamilyMember m = spec.family.family().at(2.0);
    CHECK(m.inertia[1] == Approx(2 + 31.0 / 60).epsilon(1e-15));
    CHECK(m.omega0 == core::Vec3{0.3, 0.0, 1.0});
    CHECK(e.figure.width_in == 8);
    CHECK(e.figure.height_in == 5);

    const Experiment t = load_experiment(tests_dir / "good" / "flip-timing-defaults.yaml");
    const auto& flip = std::get<FlipTimingSpec>(t.spec);
    CHECK(flip.C1 == 1);
    CHECK(flip.moments == core::Vec3{8, 5, 3});
    CHECK(flip.distance_range == Interval{1e-8, 0.5});
    CHECK(flip.samples == 25);
    CHECK(flip.level == 0.9);
    CHECK(flip.rk4);
    CHECK(flip.rk4_steps == 16384);
    CHECK(t.figure.height_in == 4.5);
    CHECK(load_experiment(figures_dir / "flip-timing.yaml").kind() == "flip_timing");
}
