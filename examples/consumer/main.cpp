// SPDX-License-Identifier: BSD-3-Clause
// The spectral parameters of one motion, from the installed libquartic: what
// `quartic-report params --c4 A --c2 B --energy E` prints as JSON, one "name value" line
// each, every number as the shortest text that reads back to the same double. One include
// brings the whole library (<quartic/core/spectral.hpp> and its siblings one by one also do).
//   quartic-consumer C4 C2 E      e.g. 0.3 -2.1 -1: inside one well of (+1,-1)
#include <quartic/quartic.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

namespace core = quartic::core;

namespace {

std::string number(double x) {
    if (!std::isfinite(x)) return "null";
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

bool read_number(const char* text, double& x) {
    char* end = nullptr;
    x = std::strtod(text, &end);
    return end != text && *end == '\0' && std::isfinite(x);
}

}  // namespace

int main(int argc, char** argv) {
    double c4 = 0, c2 = 0, E = 0;
    if (argc != 4 || !read_number(argv[1], c4) || !read_number(argv[2], c2) ||
        !read_number(argv[3], E)) {
        std::fprintf(stderr, "usage: quartic-consumer C4 C2 E (three finite numbers)\n");
        return 2;
    }
    try {
        const core::SpectralParams p = core::spectral_params({c4, c2}, E);
        std::printf("regime %s\n", std::string(core::to_string(p.kind.regime)).c_str());
        const std::pair<const char*, double> fields[] = {{"A0", p.A0},
                                                         {"A1", p.A1},
                                                         {"A2", p.A2},
                                                         {"zeta", p.zeta},
                                                         {"Omega_L", p.Omega_L},
                                                         {"k", p.k},
                                                         {"T", p.T},
                                                         {"period", p.period},
                                                         {"Omega0", p.Omega0},
                                                         {"kappa", p.kappa},
                                                         {"tau_star", core::tau_star(p)},
                                                         {"dc", p.dc}};
        for (const auto& [name, value] : fields)
            std::printf("%s %s\n", name, number(value).c_str());
        for (const core::Harmonic& h : core::harmonics(p))
            std::printf("harmonic %d %s %s\n", h.n, h.kind == core::Kind::cos ? "cos" : "sin",
                        number(h.coefficient).c_str());
    } catch (const core::DomainError& e) {
        std::fprintf(stderr, "quartic-consumer: %s\n", e.what());
        return 2;
    }
    return 0;
}
