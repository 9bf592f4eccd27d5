// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A visitor from one lambda per alternative, for exhaustive std::visit dispatch:
//
//   std::visit(overloaded{[](const Line& l) { ... }, [](const Text& t) { ... }}, artist);
//
// An alternative without a lambda is a compile error, so a new alternative must be
// handled everywhere the variant is visited.
namespace quartic::util {

template <class... F>
struct overloaded : F... {
    using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

}  // namespace quartic::util
