#include "api/environment.hpp"

#include "render3d/environment.hpp"

namespace quartic::api {

void sanitize_environment() { render3d::sanitize_gallium_driver(); }

}  // namespace quartic::api
