# SPDX-License-Identifier: BSD-3-Clause
# The 2D figure model and its Cairo/Pango renderer: knows nothing of physics.
add_library(quartic_plot STATIC
  color.cpp
  style.cpp
  markup.cpp
  ticks.cpp
  range.cpp
  figure.cpp
  layout.cpp
  layout_check.cpp
  png.cpp
  raster.cpp
  render.cpp
  text_page.cpp
  environment.cpp
  detail/text.cpp
  detail/clip.cpp
  detail/annotation.cpp
  detail/draw_axes.cpp
  detail/draw_artists.cpp
  detail/draw_legend.cpp
)
add_library(quartic::plot ALIAS quartic_plot)
quartic_layer(quartic_plot plot)
target_link_libraries(quartic_plot PRIVATE quartic::util fmt::fmt PkgConfig::CAIRO PkgConfig::PANGOCAIRO PkgConfig::LIBPNG PkgConfig::LIBDEFLATE)
# Linked into the Python module, a shared object (docs/design.md §3, "The Python module").
set_target_properties(quartic_plot PROPERTIES POSITION_INDEPENDENT_CODE ON)
