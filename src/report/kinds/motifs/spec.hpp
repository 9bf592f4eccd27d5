// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// kind: motifs (docs/design.md §2, "Two motifs"): the paper's closing remark drawn. The
// pendulum θ'' + ω0² sin θ = 0 and the double well (+1, −1), each at three energies (inside
// its separatrix, just across it, well across), with one clock, parity-selected lines
// (eq:spectral_osc) and, at the separatrix, a continuum kernel (eq:spectral_sep): 1/cosh for
// both, beside the quartic's second, 1/sinh, of (−1, +1).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/spectral.hpp"
#include "report/kinds/kind.hpp"

namespace quartic::report {

struct MotifsSpec {
    static constexpr std::string_view name = "motifs";
    static constexpr FigureSize default_size{13, 7.6};
    static const KeyTable<MotifsSpec>& keys();

    double omega0 = 1;
    // The pendulum's energies in units of its separatrix energy, e = E/(2ω0²).
    double pendulum_inside = 0.5, pendulum_near = 1.0001, pendulum_across = 4;
    // The double well's ε (its separatrix at ε = 0, the well bottoms at ε = −½).
    double quartic_inside = -0.25, quartic_near = 1e-4, quartic_across = 1;
    double window = 30;        // the time axis in Ω_L t (pendulum: ω0 t)
    double frequency_max = 6;  // the frequency axes in ω/Ω_L (pendulum: ω/ω0)
    int samples = 801;         // line points per motion
    int markers = 41;          // RK4 dots per motion
    int harmonics = 6;         // lines listed in the JSON, from the first
    int kernel_samples = 241;  // points per kernel
    std::optional<double> dt;  // the RK4 step (else the core's, per energy)
};

void read_spec(MapReader& top, MotifsSpec& spec);
Work work(const MotifsSpec& spec, const FigureSettings& figure);

enum class Motif { pendulum, quartic };

// One motion: its clock, parity and lines; the motion (θ'/ω0 or q) over the window against
// RK4; the lines and their envelope in the scaled frequency ω/Ω_L; the lines over the scale
// of their kernel (4Ω0 for the pendulum's θ', 2Ω0/ζ for q), to be read against it.
struct MotifCase {
    Motif motif = Motif::pendulum;
    std::string name;      // plain text: "pendulum, e = 0.5", "(+1, −1), ε = −0.25"
    std::string regime;    // "libration", "rotation" (pendulum); "even_dc", "odd" (quartic)
    bool dc_even = false;  // DC + even n (rotation, even_dc), else odd n
    double energy = 0;     // e or ε
    double T = 0, Omega0 = 0, k = 0, Omega_L = 0, decay = 0, dc = 0;
    std::vector<core::Harmonic> lines;  // the truncated series
    double dt = 0;
    std::size_t rk4_samples = 0;
    double max_error = 0, amplitude = 0, energy_drift = 0;
    std::vector<double> t, q;                    // scaled time Ω_L t, the motion
    std::vector<double> rk4_t, rk4_q;            // RK4 at the marker times
    std::vector<double> line_u, line_w;          // the lines (n = 0: the DC as 2 dc), ω/Ω_L
    std::vector<double> envelope_u, envelope_w;  // the envelope through them
    std::vector<double> reading_w;               // line_w over the kernel's scale
};

// The kernels at the separatrices over ω/Ω_L from 0 to frequency_max, each times ζ (the
// pendulum's F(ω)/2π): the pendulum's and the double well's 1/cosh(πu/2), and the
// (−1, +1) kernel 1/sinh(πu/2) (+inf at u = 0).
struct MotifsKernels {
    std::vector<double> u, pendulum, quartic_cosh, quartic_sinh;
};

struct MotifsResult {
    std::array<std::vector<MotifCase>, 2> rows;  // pendulum, quartic; three cases each
    MotifsKernels kernels;
};

MotifsResult compute(const Experiment& e, const MotifsSpec& spec);
Json figure_data(const Experiment& e, const MotifsSpec& spec, const MotifsResult& r);
std::vector<Metric> figure_metrics(const Experiment& e, const MotifsSpec& spec,
                                   const MotifsResult& r);
plot::Figure draw(const Experiment& e, const MotifsSpec& spec, const MotifsResult& r,
                  const plot::Style& style);

}  // namespace quartic::report
