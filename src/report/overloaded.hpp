#pragma once
// A visitor from lambdas, for exhaustive std::visit: a variant alternative without its
// lambda does not compile.
//
//   std::visit(overloaded{[](int) { ... }, [](const std::string&) { ... }}, v);

namespace quartic::report {

template <class... Fs>
struct overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
overloaded(Fs...) -> overloaded<Fs...>;

}  // namespace quartic::report
