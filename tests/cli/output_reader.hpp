// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading the command's output in the tests. JSON with yaml-cpp (JSON is a subset of
// YAML 1.2), strictly: a number must be a plain scalar that std::from_chars reads whole,
// a string a quoted scalar. CSV: a header line, then rows of numbers (an empty cell is NaN).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace quartic::cli::test {

YAML::Node parse_json(const std::string& text);
double number(const YAML::Node& node);
long long integer(const YAML::Node& node);
std::string string(const YAML::Node& node);
bool is_null(const YAML::Node& node);

struct Csv {
    std::string header;
    std::vector<std::vector<double>> rows;  // every row as wide as the header
};
Csv parse_csv(const std::string& text);

}  // namespace quartic::cli::test
