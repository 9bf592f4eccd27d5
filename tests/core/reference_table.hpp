#pragma once
// Reads the mpmath reference tables in tests/data (CSV with a header line; lines
// starting with '#' are comments): each row as named columns, text or number.
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace quartic::test {

class ReferenceTable {
public:
    explicit ReferenceTable(const std::string& relative_path) {
        const std::string path = std::string(QUARTIC_TEST_DATA) + "/" + relative_path;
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
                rows_.push_back(std::move(cells));
            }
        }
    }

    std::size_t size() const { return rows_.size(); }
    const std::string& text(std::size_t row, const std::string& column) const {
        return rows_.at(row).at(column_.at(column));
    }
    double number(std::size_t row, const std::string& column) const {
        return std::stod(text(row, column));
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
