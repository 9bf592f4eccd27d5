// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Exact sums and products of doubles as Shewchuk expansions (J. R. Shewchuk, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997):
// a value is held as a sum of non-overlapping doubles of increasing magnitude, so
// polynomials in the inputs (energies, discriminants) are evaluated without any
// rounding and rounded once at the end. Internal to the core layer.
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace quartic::core::detail {

struct TwoTerm {
    double hi = 0;  // the rounded result
    double lo = 0;  // its exact error: hi + lo is the exact value
};

// a + b exactly (Knuth's TwoSum; no assumption on magnitudes).
inline TwoTerm two_sum(double a, double b) {
    const double s = a + b;
    const double bb = s - a;
    const double err = (a - (s - bb)) + (b - bb);
    return {s, err};
}

// a * b exactly, through the fused multiply-add.
inline TwoTerm two_prod(double a, double b) {
    const double p = a * b;
    return {p, std::fma(a, b, -p)};
}

class Expansion {
public:
    // Room for the parts of every polynomial the core evaluates (the discriminant of a
    // state, the largest, adds at most 54 doubles; each add makes at most one part).
    static constexpr std::size_t capacity = 64;

    Expansion() = default;
    explicit Expansion(double a) { add(a); }
    explicit Expansion(TwoTerm t) { add(t); }

    // Shewchuk's Grow-Expansion with zero elimination, in place: exact.
    void add(double b) {
        if (b == 0) return;
        double q = b;
        std::size_t kept = 0;
        for (std::size_t i = 0; i < size_; ++i) {
            const TwoTerm t = two_sum(q, parts_[i]);
            q = t.hi;
            if (t.lo != 0) parts_[kept++] = t.lo;
        }
        if (q != 0) {
            if (kept == capacity) throw std::length_error("quartic::core::detail::Expansion: full");
            parts_[kept++] = q;
        }
        size_ = kept;
    }
    void add(TwoTerm t) {
        add(t.lo);
        add(t.hi);
    }
    void add(const Expansion& e) {
        for (std::size_t i = 0; i < e.size_; ++i) add(e.parts_[i]);
    }

    // The value rounded to double: the parts summed from the smallest, which for a
    // non-overlapping expansion errs by at most about one unit in the last place.
    double value() const {
        double s = 0;
        for (std::size_t i = 0; i < size_; ++i) s += parts_[i];
        return s;
    }
    // The exact sign (that of the largest part).
    int sign() const {
        if (size_ == 0) return 0;
        return parts_[size_ - 1] > 0 ? 1 : -1;
    }

    friend Expansion operator*(const Expansion& e, double b) {
        Expansion r;
        for (std::size_t i = 0; i < e.size_; ++i) r.add(two_prod(e.parts_[i], b));
        return r;
    }
    friend Expansion operator*(const Expansion& a, const Expansion& b) {
        Expansion r;
        for (std::size_t i = 0; i < a.size_; ++i)
            for (std::size_t j = 0; j < b.size_; ++j) r.add(two_prod(a.parts_[i], b.parts_[j]));
        return r;
    }

private:
    std::array<double, capacity> parts_;  // non-overlapping, increasing magnitude,
    std::size_t size_ = 0;                // no zeros (only the first size_ are set)
};

inline Expansion exact_square(double a) { return Expansion(two_prod(a, a)); }

// (hi + lo) / d, faithfully rounded: the exact remainder of the first quotient is
// formed with fma (exact for a division) and divided once more.
inline double divide(TwoTerm n, double d) {
    const double q = n.hi / d;
    const double r = std::fma(-q, d, n.hi) + n.lo;
    return q + r / d;
}

}  // namespace quartic::core::detail
