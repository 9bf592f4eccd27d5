# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets, built only with QUARTIC_FUZZ (clang; `make fuzz`).
add_executable(quartic-fuzz-experiment fuzz_experiment.cpp)
target_link_libraries(quartic-fuzz-experiment PRIVATE quartic::report quartic::warnings)
target_link_options(quartic-fuzz-experiment PRIVATE -fsanitize=fuzzer)
# The inputs are named as files of the good corpus, so that their style sheets resolve.
target_compile_definitions(quartic-fuzz-experiment PRIVATE
  QUARTIC_FUZZ_FILE="${PROJECT_SOURCE_DIR}/tests/report/good/fuzz-input.yaml")

# recipe's readers (report/recipe.hpp): the bytes of a PNG or JSON figure file.
add_executable(quartic-fuzz-recipe fuzz_recipe.cpp)
target_link_libraries(quartic-fuzz-recipe PRIVATE quartic::report quartic::warnings)
target_link_options(quartic-fuzz-recipe PRIVATE -fsanitize=fuzzer)
