// SPDX-License-Identifier: BSD-3-Clause
#include "api/detail/body.hpp"

#include <algorithm>
#include <string_view>

#include <fmt/format.h>

namespace quartic::api::detail {

namespace {

using Vector = Param<std::vector<double>>;

core::Vec3 read_vec3(const Vector& arg, std::string_view expected) {
    const std::vector<double>& items = finite_list(arg);
    if (items.size() != 3)
        throw UsageError(fmt::format("{}: expected {}, got {} number{} in {}", arg.name, expected,
                                     items.size(), items.size() == 1 ? "" : "s", shown(arg)));
    return {items[0], items[1], items[2]};
}

}  // namespace

void require_given(const Vector& arg) {
    if (!arg.given()) throw UsageError(fmt::format("{}: required", arg.name));
}

core::Vec3 read_inertia(const Vector& arg) {
    constexpr std::string_view expected = "three positive moments I1,I2,I3";
    const core::Vec3 I = read_vec3(arg, expected);
    if (!std::all_of(I.begin(), I.end(), [](double x) { return x > 0; }))
        throw UsageError(fmt::format("{}: expected {}, got {}", arg.name, expected, shown(arg)));
    if (const auto broken = core::triangle_violation(I))
        throw UsageError(
            fmt::format("{}: expected moments a body can have (each at most the sum "
                        "of the other two), got {}: {}",
                        arg.name, shown(arg), *broken));
    return I;
}

core::Vec3 read_omega(const Vector& arg) {
    const core::Vec3 w = read_vec3(arg, "three rates W1,W2,W3");
    if (std::all_of(w.begin(), w.end(), [](double x) { return x == 0; }))
        throw UsageError(
            fmt::format("{}: expected a nonzero angular velocity, got {} (a body at rest)",
                        arg.name, shown(arg)));
    return w;
}

BodyArgs read_body(const Vector& inertia, const Vector& omega) {
    require_given(inertia);
    require_given(omega);
    const core::Vec3 I = read_inertia(inertia);
    return {I, read_omega(omega)};
}

void refuse_body(const Vector& inertia, const Vector& omega, const core::DomainError& e) {
    throw UsageError(fmt::format("{}, {}: {}", inertia.name, omega.name, e.what()));
}

}  // namespace quartic::api::detail
