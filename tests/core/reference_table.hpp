// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reads the mpmath reference tables in tests/data (CSV with a header line; lines
// starting with '#' are comments): each row as named columns, text or number. Every
// table has the row count stated below, so that a regenerated table that lost rows (or
// kept only its header) is refused rather than passing every test over what is left.
#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace quartic::test {

// The rows each committed table holds (its script's cases times their points); a table
// not listed here is refused.
inline std::size_t expected_rows(const std::string& relative_path) {
    static const std::map<std::string, std::size_t> rows{
        {"attitude/attitude_mpmath.csv", 55},
        {"attitude/separatrix_attitude_mpmath.csv", 22},
        {"core/ellipf.csv", 224},
        {"core/ellipf_at.csv", 44},
        {"core/elliptic.csv", 26},
        {"core/energies.csv", 7},
        {"core/motion_canonical.csv", 864},
        {"core/motion_state.csv", 575},
        {"core/separatrix.csv", 52},
        {"core/spectral.csv", 48},
        {"rigid_body/euler_mpmath.csv", 459},
        {"rigid_body/separatrix_mpmath.csv", 129},
        {"pendulum/pendulum.csv", 282},
        {"polhode/polhode_mpmath.csv", 594},
        {"rigid_body/spacecraft.csv", 3},
        {"rk4/quartic_jacobi.csv", 1000},
        {"spacecraft/flip.csv", 10},
        {"spacecraft/normalized.csv", 6},
        {"wick/wick_barrier.csv", 7},
        {"wick/wick_images.csv", 157},
    };
    const auto it = rows.find(relative_path);
    if (it == rows.end())
        throw std::runtime_error("reference table " + relative_path +
                                 " has no expected row count (tests/core/reference_table.hpp)");
    return it->second;
}

class ReferenceTable {
public:
    // A table of tests/data, with the row count expected_rows gives it.
    explicit ReferenceTable(const std::string& relative_path)
        : ReferenceTable(std::string(QUARTIC_TEST_DATA) + "/" + relative_path,
                         expected_rows(relative_path)) {}

    // The table at `path`, which must hold exactly `rows` rows.
    ReferenceTable(const std::string& path, std::size_t rows) {
        std::ifstream in(path);
        if (!in) throw std::runtime_error("cannot open reference table " + path);
        std::string line;
        bool have_header = false;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            std::vector<std::string> cells = split(line);
            if (!have_header) {
                for (std::size_t i = 0; i < cells.size(); ++i) column_[cells[i]] = i;
                have_header = true;
            } else {
                if (cells.size() != column_.size())
                    throw std::runtime_error("reference table " + path + ": a row of " +
                                             std::to_string(cells.size()) + " cells under " +
                                             std::to_string(column_.size()) + " columns");
                rows_.push_back(std::move(cells));
            }
        }
        if (rows_.size() != rows)
            throw std::runtime_error("reference table " + path + " has " +
                                     std::to_string(rows_.size()) + " rows; expected " +
                                     std::to_string(rows));
    }

    std::size_t size() const { return rows_.size(); }
    const std::string& text(std::size_t row, const std::string& column) const {
        return rows_.at(row).at(column_.at(column));
    }
    // The cell as a double, rounded as strtod does (a reference value below the doubles,
    // such as 1e-443, reads as the subnormal or zero it rounds to; std::stod refuses it).
    double number(std::size_t row, const std::string& column) const {
        const std::string& cell = text(row, column);
        char* end = nullptr;
        const double value = std::strtod(cell.c_str(), &end);
        if (cell.empty() || end != cell.c_str() + cell.size())
            throw std::runtime_error("reference table: not a number: '" + cell + "'");
        return value;
    }
    // Three numbers of a row, such as a vector's components ("I1", "I2", "I3").
    std::array<double, 3> triple(std::size_t row, const std::string& a, const std::string& b,
                                 const std::string& c) const {
        return {number(row, a), number(row, b), number(row, c)};
    }
    // The rows whose `column` holds `value`, in file order.
    std::vector<std::size_t> rows_where(const std::string& column, const std::string& value) const {
        std::vector<std::size_t> out;
        for (std::size_t r = 0; r < rows_.size(); ++r)
            if (text(r, column) == value) out.push_back(r);
        return out;
    }
    // The distinct values of `column`, in order of first appearance.
    std::vector<std::string> distinct(const std::string& column) const {
        std::vector<std::string> out;
        for (std::size_t r = 0; r < rows_.size(); ++r)
            if (std::find(out.begin(), out.end(), text(r, column)) == out.end())
                out.push_back(text(r, column));
        return out;
    }

private:
    static std::vector<std::string> split(const std::string& line) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        return cells;
    }
    std::map<std::string, std::size_t> column_;
    std::vector<std::vector<std::string>> rows_;
};

}  // namespace quartic::test
