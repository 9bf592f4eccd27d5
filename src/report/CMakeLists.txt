# Experiments: YAML, figure builders, writers, report assembly.
