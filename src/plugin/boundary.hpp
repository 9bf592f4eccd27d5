// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The module side of the C boundary (loader.hpp): the factory's version check, and no
// exception crossing an extern "C" entry point. Header-only, for the modules.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

namespace quartic::plugin {

// What a module's factory returns: its table when asked for the table's own version, else
// null (the loader then refuses the module).
template <class Table>
const Table* table_of_version(const Table& table, std::uint32_t version) {
    return version == table.abi_version ? &table : nullptr;
}

// Copies text into out (size bytes, NUL-terminated, truncated to fit), if there is room.
inline void write_text(char* out, std::size_t size, const std::string& text) {
    if (out != nullptr && size > 0) (void)std::snprintf(out, size, "%s", text.c_str());
}

// Runs body: 0 when it returns, else 1 with the exception's message in error (`unknown`
// for an exception that is not a std::exception).
template <class Body>
int guarded(char* error, std::size_t error_size, const char* unknown, Body&& body) noexcept {
    try {
        body();
        return 0;
    } catch (const std::exception& e) {
        write_text(error, error_size, e.what());
    } catch (...) {
        write_text(error, error_size, unknown);
    }
    return 1;
}

}  // namespace quartic::plugin
