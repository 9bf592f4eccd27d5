// SPDX-License-Identifier: BSD-3-Clause
#include "output_reader.hpp"

#include <algorithm>

#include <charconv>
#include <limits>
#include <stdexcept>

namespace quartic::cli::test {

namespace {

// A plain (unquoted) scalar carries the non-specific tag "?", a quoted one "!".
const std::string& plain_scalar(const YAML::Node& node) {
    if (!node.IsDefined() || !node.IsScalar() || node.Tag() != "?")
        throw std::runtime_error("expected a plain JSON scalar");
    return node.Scalar();
}

template <class T>
T read_whole(const std::string& text) {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        throw std::runtime_error("not a JSON number: '" + text + "'");
    return value;
}

}  // namespace

YAML::Node parse_json(const std::string& text) { return YAML::Load(text); }

double number(const YAML::Node& node) { return read_whole<double>(plain_scalar(node)); }

long long integer(const YAML::Node& node) { return read_whole<long long>(plain_scalar(node)); }

std::string string(const YAML::Node& node) {
    if (!node.IsDefined() || !node.IsScalar() || node.Tag() != "!")
        throw std::runtime_error("expected a quoted JSON string");
    return node.Scalar();
}

bool is_null(const YAML::Node& node) { return node.IsDefined() && node.IsNull(); }

Csv parse_csv(const std::string& text) {
    Csv csv;
    std::size_t start = text.find('\n');
    if (start == std::string::npos || !text.ends_with('\n'))
        throw std::runtime_error("CSV without complete lines");
    csv.header = text.substr(0, start);
    const auto width =
        static_cast<std::size_t>(std::count(csv.header.begin(), csv.header.end(), ',')) + 1;
    for (++start; start < text.size();) {
        const std::size_t end = text.find('\n', start);
        std::vector<double> row;
        std::size_t field = start;
        while (true) {
            const std::size_t comma = std::min(text.find(',', field), end);
            // An empty cell (a reference column that ended) reads as NaN.
            row.push_back(comma == field ? std::numeric_limits<double>::quiet_NaN()
                                         : read_whole<double>(text.substr(field, comma - field)));
            if (comma == end) break;
            field = comma + 1;
        }
        if (row.size() != width) throw std::runtime_error("CSV row of the wrong width");
        csv.rows.push_back(std::move(row));
        start = end + 1;
    }
    return csv;
}

}  // namespace quartic::cli::test
