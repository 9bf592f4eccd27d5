// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one environment fix-up (docs/design.md §1, "The environment"): the variables that
// hang or crash the libraries are removed or replaced, plot's (Pango, fontconfig, GLib)
// and render3d's (Mesa). Not thread-safe (setenv): called once, in main and at the Python
// module's import, before any thread starts.
namespace quartic::api {

void sanitize_environment();

}  // namespace quartic::api
