# SPDX-License-Identifier: BSD-3-Clause
# Sourced by the install tests: `install_prefix BUILD_DIR` installs the build into a fresh
# prefix outside the build tree (the loader's build-tree fallback then cannot apply,
# src/plugin/loader.hpp) and sets PREFIX; WORK is a fresh directory for the test's
# files. Both are removed on exit. `fail MESSAGE` ends the test; any other failing
# command (set -e) names its line. Readers of a pipe read it to its end (pipefail).
set -euo pipefail
trap 'echo "FAIL: $0:$LINENO: $BASH_COMMAND" >&2' ERR

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

WORK=$(mktemp -d /tmp/quartic-install-test.XXXXXX)
trap 'rm -rf "$WORK"' EXIT

install_prefix() {
    PREFIX=$WORK/prefix
    cmake --install "$1" --prefix "$PREFIX" >"$WORK/install.log" ||
        { cat "$WORK/install.log" >&2; fail "cmake --install $1 --prefix $PREFIX"; }
}
