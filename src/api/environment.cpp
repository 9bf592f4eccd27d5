// SPDX-License-Identifier: BSD-3-Clause
#include "api/environment.hpp"

#include "plot/environment.hpp"
#include "render3d/environment.hpp"

namespace quartic::api {

void sanitize_environment() {
    plot::sanitize_environment();
    render3d::sanitize_environment();
}

}  // namespace quartic::api
