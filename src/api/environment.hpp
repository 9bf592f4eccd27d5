#pragma once
// The one environment fix-up (docs/design.md §1, "The environment"): render3d's
// GALLIUM_DRIVER. Not thread-safe (setenv): called once, in main and at the Python
// module's import, before any thread starts.
namespace quartic::api {

void sanitize_environment();

}  // namespace quartic::api
