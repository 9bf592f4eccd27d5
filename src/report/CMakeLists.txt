# Experiments: YAML loading and validation, figure builders, writers, report assembly.
add_library(quartic_report STATIC
  json.cpp
  diagnostics.cpp
  yaml_text.cpp
  yaml_node.cpp
  yaml_tree.cpp
  schema.cpp
  experiment.cpp
  experiment_cases.cpp
  experiment_spacecraft.cpp
  experiment_harmonic_map.cpp
  style_file.cpp
  pipeline.cpp
  figures/builders.cpp
  figures/common.cpp
  figures/archetypes.cpp
  figures/validation.cpp
  figures/separatrix.cpp
  figures/wick.cpp
  figures/spacecraft.cpp
  figures/spacecraft_column.cpp
  figures/harmonic_map.cpp
  figures/flip_timing.cpp
)
target_include_directories(quartic_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quartic_report PUBLIC quartic_core quartic_plot fmt::fmt yaml-cpp)
