// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: the bytes of a figure file through recipe's readers (report/recipe.hpp), the
// PNG chunk walk and the JSON events alike, as `quartic-report recipe` reads a file.
// A refusal is std::invalid_argument; anything else escaping is a finding, and so is an
// experiment given back that is not text `run` reads.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "report/recipe.hpp"
#include "report/yaml_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace quartic::report;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    std::string text;
    try {
        text = recipe_of_bytes(bytes);
    } catch (const std::invalid_argument&) {  // refused, saying why
        return 0;
    }
    if (detail::find_binary(text)) std::abort();
    return 0;
}
