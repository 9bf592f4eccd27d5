#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The installed Python module, its build and source trees out of reach: imported by
# Debian's python3 from the prefix, it runs a 3D starter with its MP4, and strace shows
# the GL and MP4 modules opened from the prefix (found relative to the Python module,
# python3 being the executable) and no file of the build or source tree touched.
#   test_python.sh BUILD_DIR SOURCE_DIR PYTHON PYTHONDIR MODULEDIR BINDIR
build=$(realpath "$1") source=$(realpath "$2") python=$3 pythondir=$4 moduledir=$5 bindir=$6
. "$(dirname "$0")/common.sh"
install_prefix "$build"
[ -n "$(ls "$PREFIX/$pythondir"/quartic.*.so)" ] || fail "no module in $PREFIX/$pythondir"
module=$PREFIX/$moduledir/quartic_render3d_gl.so
video=$PREFIX/$moduledir/quartic_video_mp4.so

cd "$WORK"
"$PREFIX/$bindir/quartic-report" new attitude >a.yaml
# A log a thread (-ff), so that no call is split over two lines when threads overlap.
strace -ff -qq -o "$WORK/strace" -e trace=%file \
    env -u QUARTIC_RENDER3D_MODULE -u QUARTIC_VIDEO_MODULE PYTHONPATH="$PREFIX/$pythondir" \
    "$python" -c '
import quartic, sys
written = quartic.run("a.yaml", "out", ["png", "mp4"])
assert sorted(written) == ["out/a.json", "out/a.mp4", "out/a.png"], written
print("python run:", written)' || fail "quartic.run of the attitude starter"
[ -s out/a.mp4 ] || fail "no out/a.mp4"
cat "$WORK"/strace.* >"$WORK/all.log"
grep -F -e "$build" -e "$source" "$WORK/all.log" &&
    fail "the installed module touched its build or source tree (lines above)"
for m in "$module" "$video"; do
    grep -F "\"$m\"" "$WORK/all.log" | grep "openat.* = [0-9]" >/dev/null || fail "$m was not opened"
done
echo "installed Python module: ok ($PREFIX/$pythondir)"
