#pragma once
// Exact sums and products of doubles as Shewchuk expansions (J. R. Shewchuk, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997):
// a value is held as a sum of non-overlapping doubles of increasing magnitude, so
// polynomials in the inputs (energies, discriminants) are evaluated without any
// rounding and rounded once at the end. Internal to the core layer.
#include <cmath>
#include <vector>

namespace quartic::core::detail {

struct TwoTerm {
    double hi = 0;  // the rounded result
    double lo = 0;  // its exact error: hi + lo is the exact value
};

// a + b exactly (Knuth's TwoSum; no assumption on magnitudes).
inline TwoTerm two_sum(double a, double b)
{
    const double s = a + b;
    const double bb = s - a;
    const double err = (a - (s - bb)) + (b - bb);
    return {s, err};
}

// a * b exactly, through the fused multiply-add.
inline TwoTerm two_prod(double a, double b)
{
    const double p = a * b;
    return {p, std::fma(a, b, -p)};
}

class Expansion {
public:
    Expansion() = default;
    explicit Expansion(double a) { add(a); }
    explicit Expansion(TwoTerm t)
    {
        add(t.lo);
        add(t.hi);
    }

    // Shewchuk's Grow-Expansion with zero elimination: exact.
    void add(double b)
    {
        if (b == 0) return;
        std::vector<double> out;
        out.reserve(parts_.size() + 1);
        double q = b;
        for (double e : parts_) {
            const TwoTerm t = two_sum(q, e);
            q = t.hi;
            if (t.lo != 0) out.push_back(t.lo);
        }
        if (q != 0) out.push_back(q);
        parts_ = std::move(out);
    }
    void add(TwoTerm t)
    {
        add(t.lo);
        add(t.hi);
    }
    void add(const Expansion& e)
    {
        for (double p : e.parts_) add(p);
    }

    // The value rounded to double: the parts summed from the smallest, which for a
    // non-overlapping expansion errs by at most about one unit in the last place.
    double value() const
    {
        double s = 0;
        for (double p : parts_) s += p;
        return s;
    }
    // The exact sign (that of the largest part).
    int sign() const
    {
        if (parts_.empty()) return 0;
        return parts_.back() > 0 ? 1 : -1;
    }

    friend Expansion operator*(const Expansion& e, double b)
    {
        Expansion r;
        for (double p : e.parts_) r.add(two_prod(p, b));
        return r;
    }
    friend Expansion operator*(const Expansion& a, const Expansion& b)
    {
        Expansion r;
        for (double p : a.parts_)
            for (double q : b.parts_) r.add(two_prod(p, q));
        return r;
    }

private:
    std::vector<double> parts_;  // non-overlapping, increasing magnitude, no zeros
};

inline Expansion exact_square(double a) { return Expansion(two_prod(a, a)); }

// (hi + lo) / d, faithfully rounded: the exact remainder of the first quotient is
// formed with fma (exact for a division) and divided once more.
inline double divide(TwoTerm n, double d)
{
    const double q = n.hi / d;
    const double r = std::fma(-q, d, n.hi) + n.lo;
    return q + r / d;
}

}  // namespace quartic::core::detail
