// SPDX-License-Identifier: BSD-3-Clause
#include "core/harmonic_map.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/detail/bracketed_root.hpp"
#include "core/detail/messages.hpp"

namespace quartic::core {

Channel channel_of(const TorqueFreeBody& b, const BodyAxis& a) {
    if (b.symmetric_axis() >= 0)
        return a.axis - 1 == b.symmetric_axis() ? Channel::even_cosine : Channel::odd_cosine;
    if (a.principal == 2) return Channel::odd_sine;
    return a.odd_parity ? Channel::odd_cosine : Channel::even_cosine;
}

namespace {

constexpr const char* map_fn = "quartic::core::harmonic_map";

bool parity_allows(Channel c, int n) { return c == Channel::even_cosine ? n % 2 == 0 : n % 2 == 1; }

// (L² - 2E I_mid)/L² = Σ I_i (I_i - I_mid) ω_i² / Σ I_i² ω_i²: zero on the Dzhanibekov
// separatrix E = L²/(2 I2), positive on the C1 > C3 branch (eq:C1C3: C1 - C3 =
// (I1 - I3)(L² - 2 E I2)/(I1 I2 I3)). The I_mid term drops out exactly.
double separatrix_function(const FamilyMember& m) {
    const Vec3& I = m.inertia;
    const Vec3& w = m.omega0;
    Vec3 sorted = I;
    std::sort(sorted.begin(), sorted.end());
    const double mid = sorted[1];
    double g = 0, L2 = 0;
    for (int i = 0; i < 3; ++i) {
        g += I[i] * (I[i] - mid) * w[i] * w[i];
        L2 += I[i] * I[i] * w[i] * w[i];
    }
    return g / L2;
}

void check_grid(const std::vector<double>& grid) {
    if (grid.size() < 2)
        throw detail::domain_error(map_fn, "needs a parameter grid of at least 2 points; got",
                                   static_cast<double>(grid.size()));
    for (std::size_t i = 0; i + 1 < grid.size(); ++i)
        if (!(grid[i] < grid[i + 1]) || !std::isfinite(grid[i + 1]))
            throw detail::domain_error(map_fn, "needs a finite increasing parameter grid; got",
                                       grid[i], "then", grid[i + 1]);
}

std::vector<double> find_separatrix(const BodyFamily& f, const std::vector<double>& grid) {
    std::vector<double> roots;
    auto g = [&](double p) { return separatrix_function(f.at(p)); };
    double ga = g(grid[0]);
    if (ga == 0) roots.push_back(grid[0]);
    for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
        const double gb = g(grid[i + 1]);
        if (gb == 0)
            roots.push_back(grid[i + 1]);
        else if (ga != 0 && (ga < 0) != (gb < 0))
            roots.push_back(detail::bracketed_root(g, grid[i], grid[i + 1], ga, gb));
        ga = gb;
    }
    return roots;
}

// One end of a bracketing interval: a grid member, or a separatrix parameter (where
// every line has gone to frequency 0 and its channel is that of the other end).
struct End {
    double p = 0;
    std::optional<MapMember> member;  // absent at a separatrix parameter
    double Omega0() const { return member ? member->Omega0 : 0.0; }
};

// The channel a line (axis, n) has on the whole interval, if it is allowed there.
std::optional<Channel> interval_channel(const End& a, const End& b, int axis, int n) {
    std::optional<Channel> c;
    for (const End* e : {&a, &b}) {
        if (!e->member || !std::isfinite(e->member->T)) continue;
        const Channel here = e->member->channels[axis];
        if (c && *c != here) return std::nullopt;
        c = here;
    }
    if (c && !parity_allows(*c, n)) return std::nullopt;
    return c;
}

double line_weight(const MapMember& m, int axis, int n) {
    for (const MapLine& l : m.lines)
        if (l.axis == axis + 1 && l.n == n) return l.weight;
    return 0;
}

bool couples(const StructuralMode& mode, int axis) {
    return mode.axes.empty() ||
           std::find(mode.axes.begin(), mode.axes.end(), axis + 1) != mode.axes.end();
}

// The crossings of line (axis, n) with one mode on [a, b].
void cross_interval(const BodyFamily& f, const End& a, const End& b, int axis, int n,
                    const StructuralMode& mode, int mode_index, const HarmonicMapOptions& opt,
                    bool last, std::vector<Crossing>& out) {
    const auto channel = interval_channel(a, b, axis, n);
    if (!channel) return;
    auto excess = [&](double p) {
        const FamilyMember m = f.at(p);
        return n * TorqueFreeBody(m.inertia, m.omega0, 1.0).Omega0() - mode.frequency;
    };
    const double fa = n * a.Omega0() - mode.frequency, fb = n * b.Omega0() - mode.frequency;
    double p;
    if (fa == 0)
        p = a.p;
    else if (fb == 0 && last)
        p = b.p;
    else if (fb != 0 && (fa < 0) != (fb < 0))
        p = detail::bracketed_root(excess, a.p, b.p, fa, fb, 50);
    else
        return;
    const MapMember m = map_member(f, p, opt.max_harmonic);
    if (m.channels[axis] != *channel) return;
    const double w = line_weight(m, axis, n);
    if (w >= opt.threshold * m.largest_weight && w > 0)
        out.push_back({p, axis + 1, n, *channel, mode.frequency, w, mode_index});
}

}  // namespace

std::string_view to_string(Channel c) {
    switch (c) {
    case Channel::odd_sine: return "odd sine";
    case Channel::odd_cosine: return "odd cosine";
    case Channel::even_cosine: return "even cosine + DC";
    }
    return "?";
}

MapMember map_member(const BodyFamily& family, double parameter, int max_harmonic) {
    MapMember m;
    m.body = family.at(parameter);
    const TorqueFreeBody b(m.body.inertia, m.body.omega0);
    m.T = b.T();
    m.Omega0 = b.Omega0();
    m.branch = b.branch();
    for (const BodyAxis& a : b.axes()) {
        const int i = a.axis - 1;
        m.channels[i] = channel_of(b, a);
        if (m.channels[i] == Channel::even_cosine && std::isfinite(m.T)) m.dc_axis = a.axis;
        m.largest_weight = std::max(m.largest_weight, std::abs(a.dc));
        for (const Harmonic& h : a.harmonics) {
            m.largest_weight = std::max(m.largest_weight, std::abs(h.coefficient));
            if (h.n <= max_harmonic && std::isfinite(m.T))
                m.lines.push_back(
                    {a.axis, h.n, m.channels[i], h.n * m.Omega0, std::abs(h.coefficient)});
        }
    }
    return m;
}

HarmonicMap harmonic_map(const BodyFamily& family, const std::vector<double>& grid,
                         const std::vector<StructuralMode>& modes,
                         const HarmonicMapOptions& options) {
    check_grid(grid);
    for (const StructuralMode& mode : modes)
        if (!(mode.frequency > 0) || !std::isfinite(mode.frequency))
            throw detail::domain_error(map_fn, "needs positive finite mode frequencies; got",
                                       mode.frequency);
    HarmonicMap map;
    for (double p : grid) map.members.push_back(map_member(family, p, options.max_harmonic));
    map.separatrix = find_separatrix(family, grid);

    // Interval ends: the grid members and the separatrix parameters between them.
    std::vector<End> ends;
    std::size_t s = 0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        for (; s < map.separatrix.size() && map.separatrix[s] < grid[i]; ++s)
            ends.push_back({map.separatrix[s], std::nullopt});
        ends.push_back({grid[i], map.members[i]});
        if (s < map.separatrix.size() && map.separatrix[s] == grid[i]) ++s;
    }
    for (std::size_t e = 0; e + 1 < ends.size(); ++e)
        for (int axis = 0; axis < 3; ++axis)
            for (int n = 1; n <= options.max_harmonic; ++n)
                for (std::size_t k = 0; k < modes.size(); ++k)
                    if (couples(modes[k], axis))
                        cross_interval(family, ends[e], ends[e + 1], axis, n, modes[k],
                                       static_cast<int>(k), options, e + 2 == ends.size(),
                                       map.crossings);
    std::stable_sort(
        map.crossings.begin(), map.crossings.end(),
        [](const Crossing& a, const Crossing& b) { return a.parameter < b.parameter; });
    return map;
}

}  // namespace quartic::core
