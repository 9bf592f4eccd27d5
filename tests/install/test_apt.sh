#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The four Debian packages installed with apt, as root, on this machine: each is used (the
# command renders a 2D and a 3D figure from standard input, its man page and bash completion
# are found; the example builds against libquartic-dev through find_package and pkg-config and
# prints what params prints; python3 imports quartic from /usr and gets the command's
# numbers), then all are purged, and nothing of them is left: no package, no file, no
# ldconfig entry, and no package that apt added for them. Refuses to run (fails) where any
# of the four is already installed, so that a user's installation is never removed.
#   test_apt.sh BUILD_DIR VERSION SOURCE_DIR
build=$1 version=$2 source=$(realpath "$3")
here=$(cd "$(dirname "$0")" && pwd)
. "$here/common.sh"
[ "$(id -u)" -eq 0 ] || fail "needs root (apt-get install)"
arch=$(dpkg --print-architecture)
packages="libquartic0 libquartic-dev quartic-report"
ls "$build/python"/quartic.*.so >/dev/null 2>&1 && packages="$packages python3-quartic"
installed() { dpkg-query -W -f='${db:Status-Status}\n' "$1" 2>/dev/null | grep -qx installed; }
for p in $packages; do installed "$p" && fail "$p is installed already: not touching it"; done

SOURCE_DATE_EPOCH=1700000000 cpack -G DEB -B "$WORK/cpack" --config "$build/CPackConfig.cmake" \
    >"$WORK/cpack.log" || { cat "$WORK/cpack.log" >&2; fail "cpack"; }
debs=$(for p in $packages; do echo "$WORK/cpack/${p}_$version-1_$arch.deb"; done)
for d in $debs; do dpkg-deb -c "$d" | awk '$1 !~ /^d/ { print substr($6, 2) }'; done >"$WORK/files"
dpkg-query -W -f='${Package}\n' | sort >"$WORK/before"

apt() { DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 -y -qq "$@"; }
# From here on the packages leave with the test, whatever happens.
purge() {
    # shellcheck disable=SC2086
    apt purge $packages >>"$WORK/apt.log" 2>&1 || true
    dpkg-query -W -f='${Package}\n' | sort >"$WORK/after"
    added=$(comm -13 "$WORK/before" "$WORK/after")
    # shellcheck disable=SC2086
    [ -z "$added" ] || apt purge $added >>"$WORK/apt.log" 2>&1 || true
}
trap 'purge; rm -rf "$WORK"' EXIT
# shellcheck disable=SC2086
apt install --no-install-recommends $debs >"$WORK/apt.log" 2>&1 ||
    { cat "$WORK/apt.log" >&2; fail "apt-get install"; }
for p in $packages; do installed "$p" || fail "$p is not installed"; done

# quartic-report: from any directory, standard input included; its man page and completion.
cd "$WORK"
[ "$(command -v quartic-report)" = /usr/bin/quartic-report ] || fail "quartic-report is not /usr/bin's"
[ "$(quartic-report --version)" = "quartic-report $version" ] || fail "--version"
quartic-report new wick | quartic-report run - -o out --format png --quiet || fail "run - (wick)"
quartic-report new attitude | quartic-report run - -o out3d --format png --quiet || fail "run - (attitude)"
[ -s out/stdin.png ] && [ -s out3d/stdin.png ] || fail "run wrote no stdin.png"
[ "$(man -w quartic-report)" = /usr/share/man/man1/quartic-report.1.gz ] || fail "man -w"
bash -c '. /usr/share/bash-completion/completions/quartic-report && complete -p quartic-report' \
    >/dev/null || fail "the bash completion"
[ -f /usr/share/zsh/vendor-completions/_quartic-report ] || fail "the zsh completion"
ldconfig -p | grep 'libquartic\.so\.' >/dev/null || fail "ldconfig does not know libquartic"

# libquartic-dev: the example against /usr, both ways, as params prints.
cp -r /usr/share/doc/quartic-report/examples/consumer consumer
cmake -S consumer -B consumer/build >"$WORK/cmake.log" 2>&1 &&
    cmake --build consumer/build >>"$WORK/cmake.log" 2>&1 || { cat "$WORK/cmake.log" >&2; fail "the example with CMake"; }
# The .pc file names no standard: the consumer chooses one, at least C++20.
# shellcheck disable=SC2046
g++ -std=c++20 -O2 consumer/main.cpp $(pkg-config --cflags --libs quartic) -o pc-consumer || fail "the example with pkg-config"
for consumer in consumer/build/quartic-consumer ./pc-consumer; do
    linked=$(ldd "$consumer" | awk '/libquartic/ { print $3 }')
    [ "$(realpath "$linked")" = "$(realpath "/usr/lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH)/libquartic.so.$version")" ] ||
        fail "$consumer links '$linked', not /usr's libquartic"
    "$consumer" 0.3 -2.1 -1 >consumer.txt || fail "$consumer"
    quartic-report params --c4 0.3 --c2 -2.1 --energy -1 >params.json
    python3 "$here/compare_params.py" params.json consumer.txt || fail "$consumer differs from params"
done

# python3-quartic: Debian's python3 finds it in /usr, outside every tree, with the command's numbers.
if [[ " $packages " == *" python3-quartic "* ]]; then
    env -u PYTHONPATH /usr/bin/python3 -c '
import json, subprocess, quartic
assert quartic.__file__.startswith("/usr/lib/python3/dist-packages/"), quartic.__file__
result = quartic.params(c4=0.3, c2=-2.1, energy=-1)
mine = {k: result[k] if isinstance(result, dict) else getattr(result, k) for k in ("T", "k")}
theirs = json.loads(subprocess.run(["quartic-report", "params", "--c4", "0.3", "--c2", "-2.1",
                                    "--energy", "-1"], capture_output=True, check=True).stdout)
assert mine["T"] == theirs["T"] and mine["k"] == theirs["k"], (mine, theirs)
print("python3-quartic:", quartic.__file__)' || fail "python3-quartic"
fi

# Purged, nothing is left.
purge
for p in $packages; do
    dpkg-query -W -f='${db:Status-Status}\n' "$p" 2>/dev/null | grep -qv not-installed &&
        fail "$p is still known to dpkg: $(dpkg -l "$p" | tail -1)"
done
left=$(while read -r f; do if [ -e "$f" ] || [ -L "$f" ]; then echo "$f"; fi; done <"$WORK/files")
[ -z "$left" ] || fail "files left after purge: $left"
for p in $packages; do [ ! -e "/usr/share/doc/$p" ] || fail "/usr/share/doc/$p is left"; done
ldconfig -p | grep 'libquartic\.so' >/dev/null && fail "ldconfig still lists libquartic"
cmp -s "$WORK/before" "$WORK/after" || fail "the installed packages differ: $(diff "$WORK/before" "$WORK/after")"
echo "apt: ok ($packages installed, used and purged)"
