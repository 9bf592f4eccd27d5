#pragma once
// Accuracy bookkeeping for the core tests: the worst error over a reference table and
// the row it happened at, so that a failing CHECK names its case.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "reference_table.hpp"

namespace quartic::test {

// "<label> t=<t>": where in a motion table a comparison was made.
inline std::string label_and_time(const ReferenceTable& t, std::size_t row)
{
    std::string w = t.text(row, "label");
    w.append(" t=").append(t.text(row, "t"));
    return w;
}

struct WorstError {
    double value = 0;
    std::string where;
    void update(double err, const std::string& at)
    {
        if (!(err <= value)) {  // a NaN counts as the worst
            value = std::isnan(err) ? std::numeric_limits<double>::infinity() : err;
            where = at;
        }
    }
    // "worst 1.2e-16 at <row>", for INFO (Catch prints doubles in fixed notation).
    std::string describe() const
    {
        std::ostringstream os;
        os.precision(3);
        os << "worst " << value;
        if (!where.empty()) os << " at " << where;
        return os.str();
    }
};

inline double relative_error(double got, double want)
{
    if (got == want) return 0;  // also equal infinities
    return std::abs(got - want) / std::abs(want);
}

}  // namespace quartic::test
