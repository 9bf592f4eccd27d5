// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Errors of the core layer. Each message names the function and the offending value,
// as Boost.Math does, so the command line can print it unchanged.
#include <stdexcept>
#include <string>

#include <quartic/export.hpp>

namespace quartic::core {

// The input asks for something the physics does not have: an energy below the
// potential minimum, a motion that is not bound, equal or non-positive moments...
// The command line maps it to exit status 2.
class QUARTIC_API DomainError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

}  // namespace quartic::core
