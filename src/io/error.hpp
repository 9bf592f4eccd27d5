// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one exception type of the io layer.
#include <stdexcept>

namespace quartic::io {

// A file or directory that cannot be written, locked or renamed. The message names it and
// the system's reason, e.g. "cannot write 'out/fig.png': No space left on device".
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace quartic::io
