#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The core-only build (docs/design.md §1, "Build options"; `make core-only`): configures
# SOURCE_DIR with CMakePresets.json's core-only preset in a fresh BUILD_DIR as if the machine
# had Boost and Catch2 alone (pkg-config finds nothing, and CMake may not find fmt,
# yaml-cpp, CLI11, zlib, nlohmann-json, Python, pybind11 or Google Benchmark), builds it,
# runs its tests, and fails if anything it built links Cairo, Pango, OSMesa, libav* or
# another library of the full build.
#   test_core_only_build.sh SOURCE_DIR BUILD_DIR [JOBS]
set -euo pipefail
trap 'echo "FAIL: $0:$LINENO: $BASH_COMMAND" >&2' ERR
source=$(cd "$1" && pwd) build=$2 jobs=${3:-2}
fail() {
    echo "FAIL: $*" >&2
    exit 1
}
case $build in /*) ;; *) build=$source/$build ;; esac
rm -rf "$build"
nothing=$(mktemp -d /tmp/quartic-core-only.XXXXXX)
trap 'rm -rf "$nothing"' EXIT

disabled=()
for package in fmt yaml-cpp CLI11 ZLIB nlohmann_json PkgConfig Python3 pybind11 benchmark; do
    disabled+=("-DCMAKE_DISABLE_FIND_PACKAGE_$package=ON")
done
(cd "$source" && PKG_CONFIG_LIBDIR=$nothing PKG_CONFIG_PATH='' \
    cmake --preset core-only -B "$build" "${disabled[@]}") >"$nothing/configure.log" 2>&1 ||
    { cat "$nothing/configure.log" >&2; fail "configuring the core-only build"; }
cmake --build "$build" -j "$jobs" >"$nothing/build.log" 2>&1 ||
    { tail -50 "$nothing/build.log" >&2; fail "building it"; }
(cd "$build" && ctest -j "$jobs" --output-on-failure >"$nothing/ctest.log" 2>&1) ||
    { tail -50 "$nothing/ctest.log" >&2; fail "its tests"; }
tests=$(sed -n 's/.*tests passed, [0-9]* tests failed out of \([0-9]*\)$/\1/p' "$nothing/ctest.log")
[ "${tests:-0}" -gt 0 ] || fail "the core-only build ran no test"

# What it built: libquartic and the core's tests, nothing of the layers above.
[ -e "$build/src/core/libquartic.so" ] || fail "no libquartic.so in $build/src/core"
[ -e "$build/tests/core/core_tests" ] || fail "no core_tests in $build/tests/core"
for layer in src/util src/plot src/io src/plugin src/render3d src/video src/report src/api src/cli \
    python; do
    [ ! -e "$build/$layer" ] || fail "the core-only build configured $layer"
done
elves=$(find "$build" -type f \( -name '*.so*' -o -perm -u+x \) -exec sh -c \
    'head -c 4 "$1" | grep -q "ELF" && echo "$1"' sh {} \;)
[ -n "$elves" ] || fail "no ELF file in $build"
forbidden='lib(cairo|pango|OSMesa|GL|avcodec|avformat|avutil|x264|yaml-cpp|fmt|png|gif|z|python)[.-]'
for elf in $elves; do
    needed=$(readelf -d "$elf" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
    linked=$(ldd "$elf" | awk '{ print $1 }')
    if bad=$(printf '%s\n%s\n' "$needed" "$linked" | grep -E "^$forbidden"); then
        fail "$elf links $(echo $bad)"
    fi
done
echo "core-only: ok ($tests tests; $(wc -w <<<"$elves") ELF files, none linking Cairo, Pango, OSMesa or libav*)"
