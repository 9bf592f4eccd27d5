// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writing to a descriptor (the command's stderr, an output file's temporary).
#include <string_view>

namespace quartic::io {

// write(2) until every byte is written, retried after EINTR; false (with errno) when a
// write fails. Nothing is buffered, so a failure is seen at once.
bool write_all(int fd, std::string_view bytes);

}  // namespace quartic::io
