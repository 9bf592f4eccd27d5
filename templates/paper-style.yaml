# The paper style for quartic-report figures. Every key maps onto one field of
# quartic::plot::Style (src/plot/style.hpp): "group: {field: value}" sets
# Style::group.field, e.g. font.family, axes.grid_width. The values below are the
# built-in defaults, so a style file needs only the keys it changes.
# Lengths and font sizes are in points (1/72 in); colours are "#rrggbb" or "#rrggbbaa".

font:
  family: DejaVu Serif     # covers Greek (σ γ ε Ω), subscript digits (₀) and − ∂ ∫
  suptitle: 14             # figure title
  title: 11                # panel titles
  label: 10                # axis labels; body text of text pages
  tick: 9                  # tick labels
  legend: 9
  annotation: 9            # text artists, page footers

lines:
  width: 1.5               # curves without their own width
  marker_size: 4.5         # marker diameter
  ring_width: 1.0          # edge of hollow (ring) markers
  area_alpha: 0.25         # opacity of shaded areas without their own

axes:
  background: "#ffffff"
  edge: "#262626"          # frame and ticks
  edge_width: 0.8
  grid: true
  grid_color: "#dedede"
  grid_width: 0.6
  ref_color: "#262626"     # reference lines (e.g. q = 0) without their own colour
  ref_width: 0.9
  tick_major: 3.5          # tick lengths
  tick_minor: 2.0
  tick_width: 0.8
  tick_direction: out      # out or in
  tick_pad: 3              # tick to tick label
  label_pad: 4             # tick labels to axis label
  title_pad: 5             # frame to panel title
  margin: 0.05             # autoscale margin, a fraction of the data span

legend:
  background: "#ffffffe0"
  edge: "#c8c8c8"
  edge_width: 0.6
  padding: 4               # frame to entries
  inset: 5                 # axes frame to legend frame
  handle_length: 20        # sample line
  handle_gap: 5            # sample to label
  row_gap: 2
  column_gap: 12

layout:
  outer_pad: 6             # figure edge to the outermost text
  wspace: 12               # between neighbouring columns' decorations
  hspace: 10               # between neighbouring rows
  suptitle_pad: 8          # figure title to the panels

background: "#ffffff"      # the figure
text: "#1a1a1a"            # every text

# Curves, markers, areas and bars without a colour take these in turn:
# blue, red, green, orange, purple, cyan, brown, grey.
cycle: ["#0b5fa5", "#d1352b", "#2a9d3b", "#e08a00", "#7b4fb0", "#3fa7c6", "#8c5a3c", "#555555"]
