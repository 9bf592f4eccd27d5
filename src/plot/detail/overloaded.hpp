#pragma once
// A visitor from one lambda per alternative, for exhaustive std::visit dispatch:
//
//   std::visit(overloaded{[](const Line& l) { ... }, [](const Text& t) { ... }, ...}, artist);
//
// An alternative without a lambda is a compile error, so a new artist type must be
// handled everywhere artists are. Give every lambda the same explicit return type.
namespace quartic::plot::detail {

template <class... F>
struct overloaded : F... {
    using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

}  // namespace quartic::plot::detail
