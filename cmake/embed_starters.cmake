# SPDX-License-Identifier: BSD-3-Clause
# Writes OUTPUT, a C++ source holding each starter experiment (STARTERS: a ;-list of
# templates/starter-KIND.yaml) as a raw string literal, for report/kinds/registry.hpp's
# starter_text. Run by src/report/CMakeLists.txt at build time, so an edited starter is
# rebuilt into the program.
set(entries "")
foreach(starter IN LISTS STARTERS)
  get_filename_component(name ${starter} NAME_WE)
  string(REPLACE "starter-" "" kind ${name})
  file(READ ${starter} text)
  string(APPEND entries "        {\"${kind}\", R\"starter(${text})starter\"},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp
"// Generated from templates/starter-*.yaml by cmake/embed_starters.cmake.
#include \"report/kinds/registry.hpp\"

#include <map>

namespace quartic::report {

std::optional<std::string_view> starter_text(std::string_view kind) {
    static const std::map<std::string, std::string, std::less<>> all{
${entries}    };
    const auto it = all.find(kind);
    if (it == all.end()) return std::nullopt;
    return std::string_view(it->second);
}

}  // namespace quartic::report
")
# Only a changed text touches the file (no rebuild of the library otherwise).
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
