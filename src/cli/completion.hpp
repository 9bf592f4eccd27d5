// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shell completions generated from the command's own CLI11 definitions (docs/design.md §3,
// "Completions"): `quartic-report --completion bash|zsh` prints the script that the build
// installs (share/bash-completion/completions/quartic-report,
// share/zsh/vendor-completions/_quartic-report). A value completes by its flag's type name:
// DIR a directory, FILE.ext (or A.x|B.y) files of those extensions, a comma-separated list
// of lowercase words (png,pdf,...) those words, a name in `words` (KIND) its list; any
// other (a number) nothing.
#include <map>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace quartic::cli {

using WordLists = std::map<std::string, std::vector<std::string>, std::less<>>;

// The completion script of `app` for the shell that the words after --completion name,
// one word, "bash" or "zsh"; throws api::UsageError naming --completion for any other
// shell, for none and for more than one word.
std::string completion_script(const CLI::App& app, const std::vector<std::string>& shell,
                              const WordLists& words);

}  // namespace quartic::cli
