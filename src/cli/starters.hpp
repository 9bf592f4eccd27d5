#pragma once
// The commented starter experiments of templates/starter-KIND.yaml, compiled into the
// program so that `quartic-report new KIND` works wherever it is installed.
#include <string>
#include <string_view>

namespace quartic::cli {

// The text of starter-KIND.yaml, or nullptr for an unknown kind.
const std::string* find_starter(std::string_view kind);
// "archetypes, separatrix, ..." in file-name order.
std::string starter_kinds();

}  // namespace quartic::cli
