// SPDX-License-Identifier: BSD-3-Clause
#include "report/json.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/wick.hpp"

namespace quartic::report {

Json Json::array(Array items) {
    Json j;
    j.value_ = std::move(items);
    return j;
}

Json Json::object(Object members) {
    Json j;
    j.value_ = std::move(members);
    return j;
}

Json& Json::push_back(Json item) {
    auto* items = std::get_if<Array>(&value_);
    if (!items) throw std::logic_error("Json::push_back: not an array");
    items->push_back(std::move(item));
    return *this;
}

Json& Json::set(std::string_view key, Json member) {
    auto* members = std::get_if<Object>(&value_);
    if (!members) throw std::logic_error("Json::set: not an object");
    for (auto& [k, v] : *members) {
        if (k == key) {
            v = std::move(member);
            return *this;
        }
    }
    members->emplace_back(std::string(key), std::move(member));
    return *this;
}

bool Json::is_container() const {
    return std::holds_alternative<Array>(value_) || std::holds_alternative<Object>(value_);
}

const Json* Json::find(std::string_view key) const {
    const auto* members = std::get_if<Object>(&value_);
    if (!members) return nullptr;
    for (const auto& [k, v] : *members)
        if (k == key) return &v;
    return nullptr;
}

std::string format_number(double x) {
    if (!std::isfinite(x)) return "null";
    return fmt::format("{:.17g}", x);
}

std::string quote(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        switch (c) {  // RFC 8259 §7
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20)
                out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
            else
                out += c;
        }
    }
    out += '"';
    return out;
}

namespace detail {
namespace {

bool holds_only_scalars(const Json::Array& items) {
    for (const auto& j : items)
        if (j.is_container()) return false;
    return true;
}

bool holds_only_scalars(const Json::Object& members) {
    for (const auto& [k, j] : members)
        if (j.is_container()) return false;
    return true;
}

void write(std::string& out, const Json& j, int indent, int depth);

// One container: inline when its members are scalars, one member a line otherwise.
// `item` writes the i-th member.
template <class Items, class WriteItem>
void write_container(std::string& out, const Items& items, char open, char close, int indent,
                     int depth, WriteItem item) {
    out += open;
    if (items.empty()) {
        out += close;
        return;
    }
    const bool inline_form = holds_only_scalars(items);
    const std::string pad(static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth + 1),
                          ' ');
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += inline_form ? ", " : ",";
        if (!inline_form) out.append(1, '\n').append(pad);
        item(items[i]);
    }
    if (!inline_form)
        out.append(1, '\n').append(
            static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth), ' ');
    out += close;
}

void write(std::string& out, const Json& j, int indent, int depth) {
    std::visit(
        [&](const auto& v) {
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, std::nullptr_t>) {
                out += "null";
            } else if constexpr (std::is_same_v<V, bool>) {
                out += v ? "true" : "false";
            } else if constexpr (std::is_same_v<V, std::int64_t>) {
                out += fmt::format("{}", v);
            } else if constexpr (std::is_same_v<V, double>) {
                out += format_number(v);
            } else if constexpr (std::is_same_v<V, std::string>) {
                out += quote(v);
            } else if constexpr (std::is_same_v<V, Json::Array>) {
                write_container(out, v, '[', ']', indent, depth,
                                [&](const Json& item) { write(out, item, indent, depth + 1); });
            } else {
                write_container(out, v, '{', '}', indent, depth, [&](const auto& member) {
                    out += quote(member.first);
                    out += ": ";
                    write(out, member.second, indent, depth + 1);
                });
            }
        },
        j.variant());
}

}  // namespace
}  // namespace detail

std::string dump(const Json& doc, int indent) {
    std::string out;
    detail::write(out, doc, indent, 0);
    return out;
}

// --- Core results as JSON ---

Json harmonic_json(const core::Harmonic& h) {
    return Json::object({{"n", h.n},
                         {"kind", h.kind == core::Kind::cos ? "cos" : "sin"},
                         {"coefficient", h.coefficient}});
}

Json harmonics_json(const std::vector<core::Harmonic>& hs) {
    Json list = Json::array();
    for (const auto& h : hs) list.push_back(harmonic_json(h));
    return list;
}

Json spectral_params_json(const core::SpectralParams& p, const std::vector<core::Harmonic>& hs,
                          bool command) {
    const bool bound = p.kind.regime != core::Regime::unbound;
    // A value of the motion's spectrum: null where there is no motion.
    auto spectral = [bound](double x) { return bound ? Json(x) : Json(); };
    const auto& a = p.kind.archetype;
    Json doc = Json::object({
        {"archetype", Json::object({{"sigma", a.sigma}, {"gamma", a.gamma}})},
        {"class", bound ? Json(p.kind.spectral_class) : Json()},
        {"regime", core::to_string(p.kind.regime)},
        {"A0", p.A0},
        {"A1", p.A1},
        {"A2", p.A2},
        {"zeta", p.zeta},
        {"Omega_L", spectral(p.Omega_L)},
        {"k", spectral(p.k)},
        {"T", spectral(p.T)},
    });
    if (command) doc.set("period", spectral(p.period));
    doc.set("Omega0", spectral(p.Omega0));
    doc.set("kappa", spectral(p.kappa));
    if (command) doc.set("tau_star", core::tau_star(p));
    doc.set("dc", spectral(p.dc));
    // No harmonics is the empty list in every regime; the regime says why (docs/design.md §3).
    doc.set("harmonics", harmonics_json(bound ? hs : std::vector<core::Harmonic>{}));
    return doc;
}

Json body_json(const core::TorqueFreeBody& body) {
    Json axes = Json::array();
    for (const auto& axis : body.axes()) {
        axes.push_back(Json::object({
            {"axis", axis.axis},
            {"class", axis.params.kind.spectral_class},
            {"regime", core::to_string(axis.params.kind.regime)},
            {"parity", axis.odd_parity ? "odd" : "even"},
            {"dc", axis.dc},
            {"harmonics", harmonics_json(axis.harmonics)},
        }));
    }
    return Json::object({
        {"E", body.E()},
        {"L2", body.L2()},
        {"C1", body.C1()},
        {"C3", body.C3()},
        {"T", body.T()},
        {"Omega0", body.Omega0()},
        {"branch", core::to_string(body.branch())},
        {"axes", std::move(axes)},
    });
}

}  // namespace quartic::report
