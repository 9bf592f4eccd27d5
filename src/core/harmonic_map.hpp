// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The harmonic map of sec:spacecraft ("Resonance avoidance", "Control via inertia
// modulation"): over a family of bodies, the lines nΩ0 each axis may carry, in its parity
// channel (eq:proof_space_class: the intermediate axis odd sine harmonics, a stable axis
// odd cosine harmonics (k < 1) or even cosine harmonics and DC (k > 1)), with their
// spectral weights; where the lines of enough weight meet structural mode frequencies;
// and where the family crosses the Dzhanibekov separatrix, the DC branch moving from
// one stable axis to the other.
//
//   const BodyFamily f = BodyFamily::energy_sweep({3, 2, 1}, 1.0);
//   const HarmonicMap m = harmonic_map(f, linear_grid(0.8, 1.2, 201), {{"panel", 0.9, {}}});
//   m.separatrix;  // {1.0}
//   m.crossings;   // {parameter, axis, n, frequency, weight} where nΩ0 = 0.9
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <quartic/core/body_family.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

enum class Channel {
    odd_sine,     // class 2: the intermediate axis
    odd_cosine,   // class 1, k < 1 (and a symmetric top's rotating pair)
    even_cosine,  // class 1, k > 1: even harmonics and the DC term
};
QUARTIC_API std::string_view to_string(Channel c);  // "odd sine", "odd cosine", "even cosine + DC"

// The channel of one axis of a body (a symmetric top: its symmetric axis even, the
// rotating pair odd cosine).
Channel channel_of(const TorqueFreeBody& b, const BodyAxis& a);

// One allowed line of one axis: the harmonic n of the shared clock, n Ω0.
struct MapLine {
    int axis = 0;  // body axis 1..3 (the user's order)
    int n = 0;
    Channel channel = Channel::odd_cosine;
    double frequency = 0;  // n Ω0
    double weight = 0;     // |c_n| or |s_n|, in units of ω
};

struct MapMember {
    FamilyMember body;
    double T = 0;       // eq:Dzhanibekov_period (+inf on the separatrix)
    double Omega0 = 0;  // 2π/T
    Branch branch = Branch::separatrix;
    int dc_axis = 0;  // the body axis carrying the DC term, 0 if none
    std::array<Channel, 3> channels{};
    double largest_weight = 0;   // the largest |coefficient| of the three axes, DC included
    std::vector<MapLine> lines;  // n <= max_harmonic, allowed channels only
};

// A structural mode: a frequency, and the body axes it couples to (empty: all three).
struct StructuralMode {
    std::string name;
    double frequency = 0;
    std::vector<int> axes;
};

// An allowed line meeting a mode: n Ω0(parameter) = mode frequency, found by TOMS 748
// in the parameter between grid points where n Ω0 - frequency changes sign, with the
// line's weight there at least threshold · largest_weight.
struct Crossing {
    double parameter = 0;
    int axis = 0;
    int n = 0;
    Channel channel = Channel::odd_cosine;
    double frequency = 0;  // the mode's
    double weight = 0;
    int mode = 0;  // index into the modes given
};

struct HarmonicMapOptions {
    int max_harmonic = 15;
    double threshold = 1e-3;  // crossing weight relative to the member's largest weight
};

struct HarmonicMap {
    std::vector<MapMember> members;   // one per grid parameter, in grid order
    std::vector<Crossing> crossings;  // ordered by parameter
    std::vector<double> separatrix;   // parameters with L² = 2 E I2 (C1 = C3)
};

// The map over an increasing parameter grid. Members whose motion has no period (on
// the separatrix) carry no lines. Crossings and separatrix parameters are found by
// bracketing between neighbouring grid points (and the separatrix parameters), so a pair
// of roots closer than the grid spacing can be missed. Throws DomainError for a grid
// that is not increasing, has fewer than 2 points, leaves the family's geometry, or a
// mode frequency that is not positive.
QUARTIC_API HarmonicMap harmonic_map(const BodyFamily& family, const std::vector<double>& grid,
                                     const std::vector<StructuralMode>& modes,
                                     const HarmonicMapOptions& options = {});

// The member at one parameter value (what harmonic_map samples).
QUARTIC_API MapMember map_member(const BodyFamily& family, double parameter, int max_harmonic);

}  // namespace quartic::core
