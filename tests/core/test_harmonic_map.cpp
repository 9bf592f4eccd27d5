// SPDX-License-Identifier: BSD-3-Clause
// The harmonic map (core/harmonic_map.hpp) against a brute-force scan written here
// independently: its own geometry (I + m d² off the mass's axis, ω = h/I), its own
// parity channels from TorqueFreeBody, n Ω0 on a fine grid, sign changes by linear
// interpolation. The crossings and the separatrix must be the same.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/grid.hpp"
#include "core/error.hpp"
#include "core/harmonic_map.hpp"

using namespace quartic::core;

namespace {

// The family: base (3, 2, 1), 0.2 moved along axis 3 to distance d, body-frame angular
// momentum h = (1, 0, 0.5) held.
TorqueFreeBody brute_body(double d) {
    const Vec3 I{3 + 0.2 * d * d, 2 + 0.2 * d * d, 1};
    const Vec3 h{1.0, 0.0, 0.5};
    return TorqueFreeBody(I, {h[0] / I[0], h[1] / I[1], h[2] / I[2]});
}

// 0 odd sine, 1 odd cosine, 2 even cosine; -1 without a period.
int brute_channel(const TorqueFreeBody& b, int axis) {
    if (!std::isfinite(b.T())) return -1;
    const BodyAxis& a = b.axes()[axis];
    if (a.principal == 2) return 0;
    return a.odd_parity ? 1 : 2;
}

struct BruteCrossing {
    double p;
    int axis, n, mode;
};

struct BruteScan {
    std::vector<BruteCrossing> crossings;
    std::vector<double> separatrix;
};

BruteScan brute_scan(double lo, double hi, int points, const std::vector<double>& freqs,
                     const std::vector<std::vector<int>>& mode_axes, int max_n) {
    BruteScan out;
    std::vector<double> p(points);
    std::vector<TorqueFreeBody> bodies;
    for (int i = 0; i < points; ++i) {
        p[i] = lo + (hi - lo) * i / (points - 1);
        bodies.push_back(brute_body(p[i]));
    }
    for (int i = 0; i + 1 < points; ++i) {
        const TorqueFreeBody &a = bodies[i], &b = bodies[i + 1];
        const double ga = a.C1() - a.C3(), gb = b.C1() - b.C3();
        if ((ga < 0) != (gb < 0))
            out.separatrix.push_back(p[i] + (p[i + 1] - p[i]) * ga / (ga - gb));
        for (int axis = 0; axis < 3; ++axis) {
            const int ca = brute_channel(a, axis), cb = brute_channel(b, axis);
            if (ca < 0 || ca != cb) continue;
            for (int n = 1; n <= max_n; ++n) {
                if ((ca == 2) != (n % 2 == 0)) continue;
                for (std::size_t k = 0; k < freqs.size(); ++k) {
                    const auto& ax = mode_axes[k];
                    if (!ax.empty() && std::find(ax.begin(), ax.end(), axis + 1) == ax.end())
                        continue;
                    const double fa = n * a.Omega0() - freqs[k], fb = n * b.Omega0() - freqs[k];
                    if ((fa < 0) != (fb < 0))
                        out.crossings.push_back({p[i] + (p[i + 1] - p[i]) * fa / (fa - fb),
                                                 axis + 1, n, static_cast<int>(k)});
                }
            }
        }
    }
    return out;
}

}  // namespace

TEST_CASE("Crossings and the separatrix agree with an independent brute-force scan",
          "[harmonic_map]") {
    const BodyFamily f =
        BodyFamily::moving_mass({3, 2, 1}, 3, 0.2, SpinHold::momentum, {1.0, 0.0, 0.5});
    const std::vector<StructuralMode> modes{{"panel", 0.5, {}}, {"boom", 1.3, {1, 3}}};
    const HarmonicMap map = harmonic_map(f, linear_grid(0, 3, 61), modes, {5, 0.0});
    const BruteScan brute = brute_scan(0, 3, 30001, {0.5, 1.3}, {{}, {1, 3}}, 5);

    REQUIRE(map.separatrix.size() == 1);
    REQUIRE(brute.separatrix.size() == 1);
    CHECK(map.separatrix[0] == Approx(brute.separatrix[0]).margin(1e-7));

    INFO("production " << map.crossings.size() << ", brute force " << brute.crossings.size());
    REQUIRE(map.crossings.size() == brute.crossings.size());
    REQUIRE(map.crossings.size() >= 8);
    for (const Crossing& c : map.crossings) {
        INFO("crossing at " << c.parameter << ": axis " << c.axis << ", n " << c.n << ", mode "
                            << c.mode);
        const auto match = std::find_if(
            brute.crossings.begin(), brute.crossings.end(), [&](const BruteCrossing& b) {
                return b.axis == c.axis && b.n == c.n && b.mode == c.mode &&
                       std::abs(b.p - c.parameter) < 1e-6;
            });
        CHECK(match != brute.crossings.end());
        // The line is where the mode is, with its weight from the body there.
        const TorqueFreeBody b = brute_body(c.parameter);
        CHECK(c.n * b.Omega0() == Approx(c.frequency).epsilon(1e-12));
        CHECK(c.frequency == modes[c.mode].frequency);
        double w = 0;
        for (const Harmonic& h : b.axes()[c.axis - 1].harmonics)
            if (h.n == c.n) w = std::abs(h.coefficient);
        CHECK(c.weight == Approx(w).epsilon(1e-9));
    }
    CHECK(std::is_sorted(
        map.crossings.begin(), map.crossings.end(),
        [](const Crossing& a, const Crossing& b) { return a.parameter < b.parameter; }));
}

TEST_CASE("Members carry the allowed lines in their parity channels", "[harmonic_map]") {
    const BodyFamily f = BodyFamily::energy_sweep({3, 2, 1}, 1.0);
    const HarmonicMap map = harmonic_map(f, linear_grid(0.8, 1.2, 41), {}, {9, 1e-3});
    // The Dzhanibekov condition E = L²/(2 I2) is ratio 1.
    REQUIRE(map.separatrix.size() == 1);
    CHECK(map.separatrix[0] == Approx(1).margin(1e-14));
    for (const MapMember& m : map.members) {
        INFO("ratio " << m.body.parameter);
        CHECK(m.channels[1] == Channel::odd_sine);
        if (m.body.parameter < 1 - 1e-9) {
            CHECK(m.dc_axis == 1);  // C1 > C3: rotation about the major axis
            CHECK(m.channels[0] == Channel::even_cosine);
            CHECK(m.channels[2] == Channel::odd_cosine);
        } else if (m.body.parameter > 1 + 1e-9) {
            CHECK(m.dc_axis == 3);  // the DC branch has moved to the minor axis
            CHECK(m.channels[0] == Channel::odd_cosine);
            CHECK(m.channels[2] == Channel::even_cosine);
        }
        const TorqueFreeBody b(m.body.inertia, m.body.omega0);
        if (!std::isfinite(b.T())) {
            CHECK(m.lines.empty());
            continue;
        }
        for (const MapLine& l : m.lines) {
            CHECK(l.n <= 9);
            CHECK(l.frequency == Approx(l.n * b.Omega0()).epsilon(1e-15));
            CHECK((l.channel == Channel::even_cosine) == (l.n % 2 == 0));
            CHECK(l.channel == m.channels[l.axis - 1]);
            CHECK(l.weight > 0);
            CHECK(l.weight <= m.largest_weight);
        }
    }
}

TEST_CASE("The weight threshold and the mode's axes select crossings", "[harmonic_map]") {
    const BodyFamily f =
        BodyFamily::moving_mass({3, 2, 1}, 3, 0.2, SpinHold::momentum, {1.0, 0.0, 0.5});
    const auto grid = linear_grid(0, 3, 61);
    const HarmonicMap all = harmonic_map(f, grid, {{"m", 0.5, {}}}, {9, 0.0});
    const HarmonicMap heavy = harmonic_map(f, grid, {{"m", 0.5, {}}}, {9, 0.05});
    CHECK(heavy.crossings.size() < all.crossings.size());
    CHECK(!heavy.crossings.empty());
    for (const Crossing& c : heavy.crossings) {
        const MapMember m = map_member(f, c.parameter, 9);
        CHECK(c.weight >= 0.05 * m.largest_weight);
    }
    const HarmonicMap middle_only = harmonic_map(f, grid, {{"m", 0.5, {2}}}, {9, 0.0});
    CHECK(!middle_only.crossings.empty());
    for (const Crossing& c : middle_only.crossings) {
        CHECK(c.axis == 2);
        CHECK(c.channel == Channel::odd_sine);
    }
}

TEST_CASE("Grids and modes the map cannot use are refused", "[harmonic_map]") {
    const BodyFamily f = BodyFamily::energy_sweep({3, 2, 1}, 1.0);
    CHECK_THROWS_AS(harmonic_map(f, {0.9}, {}), DomainError);
    CHECK_THROWS_AS(harmonic_map(f, {0.9, 0.8}, {}), DomainError);
    CHECK_THROWS_AS(harmonic_map(f, {0.9, 1.1}, {{"m", 0.0, {}}}), DomainError);
    CHECK_THROWS_AS(harmonic_map(f, {0.5, 1.1}, {}), DomainError);  // below I2/I1
    CHECK(to_string(Channel::even_cosine) == "even cosine + DC");
}
