# SPDX-License-Identifier: BSD-3-Clause
# quartic_module(TARGET LAYER L LOADER T OPTION O FOUND F MISSING TEXT MACRO_PREFIX P
#                SOURCES ... LINK ...): an optional module (docs/design.md §1), a MODULE
# library exporting one C factory, and where the loader library T (holding its
# plugin::Module) finds the build tree's copy. Built when the option O is on and F is true;
# otherwise why not (O off, or TEXT, what the build lacked, not found) goes into the
# loader's message. Defines P_BUILD_MODULE and P_MISSING for T, and sets TARGET_BUILT in
# the caller's scope (the tests read it).
function(quartic_module target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LAYER;LOADER;OPTION;FOUND;MISSING;MACRO_PREFIX"
                        "SOURCES;LINK")
  if(NOT ${arg_OPTION} OR NOT arg_FOUND)
    if(${arg_OPTION})
      set(why "${arg_MISSING} not found when it was configured")
    else()
      set(why "configured with ${arg_OPTION}=OFF")
    endif()
    message(STATUS "${target}: not built, ${why}")
    set(${target}_BUILT OFF PARENT_SCOPE)
    target_compile_definitions(${arg_LOADER} PRIVATE ${arg_MACRO_PREFIX}_BUILD_MODULE=""
                               ${arg_MACRO_PREFIX}_MISSING="${why}")
    return()
  endif()
  set(${target}_BUILT ON PARENT_SCOPE)
  add_library(${target} MODULE ${arg_SOURCES})
  quartic_layer(${target} ${arg_LAYER})
  target_link_libraries(${target} PRIVATE ${arg_LINK} quartic::plugin_boundary)
  # Not under QUARTIC_FUZZ: clang's sanitizer runtimes are linked into the executable
  # only, and the module finds them there when loaded.
  if(NOT QUARTIC_FUZZ)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Installed where the loader looks first after the override (src/plugin/loader.hpp).
  install(TARGETS ${target} LIBRARY DESTINATION ${QUARTIC_INSTALL_MODULEDIR})
  # The build tree's module is the loader's last resort for the build tree's programs
  # (after the override and the installed place); building anything that links the
  # loader builds it.
  target_compile_definitions(${arg_LOADER} PRIVATE
    ${arg_MACRO_PREFIX}_BUILD_MODULE="$<TARGET_FILE:${target}>" ${arg_MACRO_PREFIX}_MISSING="")
  add_dependencies(${arg_LOADER} ${target})
endfunction()
