// SPDX-License-Identifier: BSD-3-Clause
#include "api/arguments.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace quartic::api {

namespace {

template <class T>
std::string shown_as(const Param<T>& p, std::string value) {
    return p.text ? fmt::format("'{}'", *p.text) : value;
}

}  // namespace

std::string shown(const Param<double>& p) { return shown_as(p, fmt::format("{}", *p)); }
std::string shown(const Param<long long>& p) { return shown_as(p, fmt::format("{}", *p)); }
std::string shown(const Param<std::vector<double>>& p) {
    return shown_as(p, fmt::format("[{}]", fmt::join(*p, ", ")));
}
std::string shown(const Param<std::vector<std::string>>& p) {
    std::string items;
    for (const std::string& name : *p)
        items += fmt::format("{}'{}'", items.empty() ? "" : ", ", name);
    return shown_as(p, "[" + items + "]");  // as Python's repr: ['png', 'pdf']
}

std::string with_value(std::string_view name, std::string_view placeholder,
                       std::string_view keyword_placeholder) {
    if (name.starts_with('-')) return fmt::format("{} {}", name, placeholder);
    return fmt::format("{}={}", name,
                       keyword_placeholder.empty() ? placeholder : keyword_placeholder);
}

double finite(const Param<double>& p) {
    if (!std::isfinite(*p))
        throw UsageError(fmt::format("{}: expected a finite number, got {}", p.name, shown(p)));
    return *p;
}

double read_tol(const Param<double>& tol) {
    if (!tol.given()) return 1e-16;
    const double x = finite(tol);
    if (!(x > 0 && x < 1))
        throw UsageError(
            fmt::format("{}: expected a number in (0, 1), got {}", tol.name, shown(tol)));
    return x;
}

const std::vector<double>& finite_list(const Param<std::vector<double>>& p) {
    if (p->empty())
        throw UsageError(fmt::format("{}: expected at least one number, got none", p.name));
    for (std::size_t i = 0; i < p->size(); ++i)
        if (!std::isfinite((*p)[i]))
            throw UsageError(fmt::format("{}: expected finite numbers, got {} (item {})", p.name,
                                         (*p)[i], i + 1));
    return *p;
}

int sign(const Param<double>& p) {
    const double x = *p;
    if (x != -1 && x != 0 && x != 1)
        throw UsageError(fmt::format("{}: expected -1, 0 or 1, got {}", p.name, shown(p)));
    return static_cast<int>(x);
}

}  // namespace quartic::api
