#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# libquartic from the prefix: every public header (<quartic/core/NAME.hpp>, the umbrella
# <quartic/quartic.hpp>, <quartic/version.hpp>) compiles on its own with the prefix's include
# directory and no Boost header; quartic.pc names no -std= (consumers choose C++20 or later);
# the installed example (share/doc/.../consumer, #include <quartic/quartic.hpp>) builds with
# find_package(quartic CONFIG) and with pkg-config, links the prefix's shared library, and
# prints what `quartic-report params` prints for the same motions, bit for bit.
#   test_library.sh BUILD_DIR BINDIR INCLUDEDIR LIBDIR DOCDIR
build=$1 bindir=$2 includedir=$3 libdir=$4 docdir=$5
here=$(cd "$(dirname "$0")" && pwd)
. "$here/common.sh"
install_prefix "$build"
include=$PREFIX/$includedir
[ ! -e "$include/quartic/core/detail" ] || fail "quartic/core/detail is installed"
headers=$(cd "$include" && ls quartic/core/*.hpp quartic/*.hpp)
[ -n "$headers" ] || fail "no header in $include/quartic"
for h in quartic/quartic.hpp quartic/version.hpp quartic/export.hpp; do
    grep -qx "$h" <<<"$headers" || fail "$h is not installed"
done
for h in $headers; do
    deps=$(echo "#include <$h>" | g++ -std=c++20 -I"$include" -x c++ -M - -o -) ||
        fail "$h does not compile alone from the prefix"
    grep -q boost/ <<<"$deps" && fail "$h includes Boost (the package finds no Boost)"
done

example=$PREFIX/$docdir/examples/consumer
cmake -S "$example" -B "$WORK/cmake" -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release \
    >"$WORK/cmake.log" || { cat "$WORK/cmake.log" >&2; fail "configuring the example"; }
cmake --build "$WORK/cmake" >>"$WORK/cmake.log" || { cat "$WORK/cmake.log" >&2; fail "building it"; }
export PKG_CONFIG_PATH=$PREFIX/$libdir/pkgconfig
cflags=$(pkg-config --cflags quartic)
[[ $cflags != *-std=* ]] || fail "quartic.pc chooses the consumer's standard: $cflags"
# shellcheck disable=SC2046
g++ -std=c++20 -O2 "$example/main.cpp" $(pkg-config --cflags --libs quartic) -o "$WORK/pc-consumer" ||
    fail "building the example with pkg-config"

library=$(realpath "$PREFIX/$libdir/libquartic.so")
for consumer in "$WORK/cmake/quartic-consumer" "$WORK/pc-consumer"; do
    linked=$(LD_LIBRARY_PATH=$PREFIX/$libdir ldd "$consumer" | awk '/libquartic/ { print $3 }')
    [ "$(realpath "$linked")" = "$library" ] || fail "$consumer links '$linked', not $library"
done

for motion in "0.3 -2.1 -1" "-0.5 1 0.2" "1 1 2" "0.25 -1 1e-9"; do
    read -r c4 c2 E <<<"$motion"
    "$PREFIX/$bindir/quartic-report" params --c4 "$c4" --c2 "$c2" --energy "$E" >"$WORK/params.json" ||
        fail "params $motion"
    "$WORK/cmake/quartic-consumer" $motion >"$WORK/cmake.txt" || fail "cmake consumer $motion"
    LD_LIBRARY_PATH=$PREFIX/$libdir "$WORK/pc-consumer" $motion >"$WORK/pc.txt" ||
        fail "pkg-config consumer $motion"
    cmp -s "$WORK/cmake.txt" "$WORK/pc.txt" || fail "the two builds differ for $motion"
    python3 "$here/compare_params.py" "$WORK/params.json" "$WORK/cmake.txt" ||
        fail "the consumer and params differ for $motion"
done
echo "library: ok ($(wc -w <<<"$headers") headers)"
