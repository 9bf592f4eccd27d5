// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A small JSON value and writer (docs/design.md §3): numbers with 17 significant digits,
// every non-finite number written as null (JSON has no NaN or infinity), strings
// escaped per RFC 8259 §7, object members kept in insertion order.
//
//   Json doc = Json::object({{"T", 4.44}, {"k", std::nan("")}});
//   dump(doc);  // {"T": 4.4400000000000004, "k": null}
//
// The second half converts core results (spectral parameters, harmonics, the
// torque-free body) to the objects the command line prints, so the report layer can
// write the same shapes.
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/rigid_body.hpp"
#include "core/spectral.hpp"

namespace quartic::report {

class Json {
public:
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>;

    Json() = default;  // null
    Json(std::nullptr_t) {}
    Json(bool b) : value_(b) {}
    template <class I>
    requires(std::is_integral_v<I> && !std::is_same_v<I, bool>) Json(I i)
        : value_(static_cast<std::int64_t>(i)) {}
    Json(double d) : value_(d) {}
    Json(std::string s) : value_(std::move(s)) {}
    Json(std::string_view s) : value_(std::string(s)) {}
    Json(const char* s) : value_(std::string(s)) {}

    static Json array(Array items = {});
    static Json object(Object members = {});

    // Arrays: append. Objects: set a member, replacing one of the same key.
    Json& push_back(Json item);
    Json& set(std::string_view key, Json member);

    bool is_null() const { return std::holds_alternative<std::nullptr_t>(value_); }
    bool is_container() const;
    // The member of that key, or nullptr (also when this is not an object).
    const Json* find(std::string_view key) const;

    const auto& variant() const { return value_; }

private:
    std::variant<std::nullptr_t, bool, std::int64_t, double, std::string, Array, Object> value_;
};

// "{:.17g}", or "null" for NaN and ±inf: enough digits that reading it back gives the
// same double.
std::string format_number(double x);

// The string in double quotes with ", \ and control characters escaped. Bytes >= 0x80
// are copied unchanged (the text is taken to be UTF-8).
std::string quote(std::string_view s);

// The text of a document. A container holding only scalars is written on one line;
// one holding containers puts each member on its own line, indented by `indent`.
std::string dump(const Json& doc, int indent = 2);

// --- Core results as JSON (the shapes of docs/design.md §3) ---

// {n, kind ("cos"/"sin"), coefficient}.
Json harmonic_json(const core::Harmonic& h);
Json harmonics_json(const std::vector<core::Harmonic>& hs);

// The object `quartic-report params` prints: archetype, class, regime, A0, A1, A2,
// zeta, Omega_L, k, T, Omega0, kappa, dc, harmonics. In the unbound regime, where no
// motion and so no spectrum exists, class, Omega_L, k, T, Omega0, kappa and dc are null
// and harmonics is [] (as for a separatrix or an equilibrium: no discrete series). With
// `command` (the params command), two more fields: period, the motion's own period,
// follows T, the clock of the series (T/2 on even_dc, else T; docs/design.md §3), and
// tau_star, the blow-up time of the imaginary-time image κ/Ω_L (core/wick.hpp), follows
// kappa: null where infinite (the harmonic archetype) or undefined (equilibrium,
// unbound).
Json spectral_params_json(const core::SpectralParams& p, const std::vector<core::Harmonic>& hs,
                          bool command = false);

// The object `quartic-report spacecraft` prints: E, L2, C1, C3, T, Omega0, branch, and
// axes in the user's order, each {axis, class, regime, parity, dc, harmonics}.
Json body_json(const core::TorqueFreeBody& body);

}  // namespace quartic::report
