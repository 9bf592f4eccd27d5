// SPDX-License-Identifier: BSD-3-Clause
#include "report/diagnostics.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

namespace quartic::report {

std::string Diagnostic::to_string() const {
    if (!position.known()) return fmt::format("{}: error: {}", file, message);
    return fmt::format("{}:{}:{}: error: {}", file, position.line, position.column, message);
}

Diagnostics::Diagnostics(std::string file, std::size_t cap)
    : file_(std::move(file)), cap_(cap == 0 ? 1 : cap) {}

void Diagnostics::error(Position at, std::string message) {
    if (full_) return;
    if (list_.size() == cap_) {
        full_ = true;
        list_.push_back({file_, Position{},
                         fmt::format("expected at most {} errors per file, got more "
                                     "(the rest are not reported)",
                                     cap_)});
        return;
    }
    list_.push_back({file_, at, std::move(message)});
}

void Diagnostics::sort_by_position() {
    const auto end = full_ ? list_.end() - 1 : list_.end();
    std::stable_sort(list_.begin(), end, [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.position.line, a.position.column) <
               std::pair(b.position.line, b.position.column);
    });
}

void Diagnostics::throw_if_any() const {
    if (!list_.empty()) throw InputError(list_);
}

namespace {
std::string join(const std::vector<Diagnostic>& list) {
    std::string out;
    for (const auto& d : list) {
        if (!out.empty()) out += '\n';
        out += d.to_string();
    }
    return out;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace quartic::report
