// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the report tests: a temporary directory for generated inputs, and how
// Catch prints a Position.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "report/diagnostics.hpp"
#include "temp_dir.hpp"

namespace Catch {
template <>
struct StringMaker<quartic::report::Position> {
    static std::string convert(const quartic::report::Position& p) {
        return std::to_string(p.line) + ":" + std::to_string(p.column);
    }
};
}  // namespace Catch

namespace quartic::report::test {

using quartic::test::TempDir;  // tests/support/temp_dir.hpp

}  // namespace quartic::report::test
