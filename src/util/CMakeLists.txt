# SPDX-License-Identifier: BSD-3-Clause
# Header-only helpers that any layer may use and that know nothing of the others.
add_library(quartic_util INTERFACE)
add_library(quartic::util ALIAS quartic_util)
quartic_layer(quartic_util util)
