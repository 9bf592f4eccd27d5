#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The installed command from another directory, its build and source trees out of
# reach: `new` and `run` of a 2D starter (PNG, PDF, JSON) and of a 3D one with its MP4 (the
# installed GL and MP4 modules), `--version`; strace shows that no file of the build or
# source tree is touched and that the modules come from the prefix; without the installed
# GL module a 3D run fails rather than fall back on the build tree's; a moved prefix works.
#   test_command.sh BUILD_DIR SOURCE_DIR VERSION BINDIR MODULEDIR
build=$(realpath "$1") source=$(realpath "$2") version=$3 bindir=$4 moduledir=$5
. "$(dirname "$0")/common.sh"
install_prefix "$build"
qr=$PREFIX/$bindir/quartic-report
module=$PREFIX/$moduledir/quartic_render3d_gl.so
video=$PREFIX/$moduledir/quartic_video_mp4.so
[ -x "$qr" ] || fail "no $qr"
[ -f "$module" ] || fail "no $module"
[ -f "$video" ] || fail "no $video"

cd "$WORK"
mkdir run && cd run
[ "$("$qr" --version)" = "quartic-report $version" ] || fail "--version: $("$qr" --version)"

# Every file the commands open or execute, and every module search, in one log. A log a
# thread (-ff), so that no call is split over two lines when threads overlap.
traced() {
    local status=0
    rm -f "$WORK"/strace.*
    strace -ff -qq -o "$WORK/strace" -e trace=%file env -u QUARTIC_RENDER3D_MODULE \
        -u QUARTIC_VIDEO_MODULE "$@" || status=$?
    cat "$WORK"/strace.* >>"$WORK/all.log"
    return $status
}
: >"$WORK/all.log"
traced "$qr" new validation >v.yaml || fail "new validation"
traced "$qr" run v.yaml -o out --quiet || fail "run v.yaml"
traced "$qr" new attitude >a.yaml || fail "new attitude"
traced "$qr" run a.yaml -o out --quiet --format png,pdf,mp4 || fail "run a.yaml"
for f in v.png v.pdf v.json a.png a.pdf a.json a.mp4; do
    [ -s "out/$f" ] || fail "run wrote no out/$f"
done
[ "$(head -c 8 out/v.png | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "v.png is no PNG"
[ "$(head -c 5 out/v.pdf)" = "%PDF-" ] || fail "v.pdf is no PDF"
python3 -c 'import json, sys; json.load(open(sys.argv[1]))' out/a.json || fail "a.json is no JSON"

grep -F -e "$build" -e "$source" "$WORK/all.log" &&
    fail "the installed command touched its build or source tree (lines above)"
for m in "$module" "$video"; do
    grep -F "\"$m\"" "$WORK/all.log" | grep "openat.* = [0-9]" >/dev/null || fail "$m was not opened"
done

# The same run without the installed module: no fallback, a clear error naming that path.
mv "$module" "$module.away"
set +e
"$qr" run a.yaml -o out2 --quiet --format png 2>err.txt
status=$?
set -e
mv "$module.away" "$module"
[ $status -eq 1 ] || fail "without the installed module: exit $status, expected 1"
grep -qF "$module: no such file" err.txt || fail "the error does not name $module: $(cat err.txt)"
grep -qF "$build" err.txt && fail "the installed command looked in its build tree: $(cat err.txt)"
# A moved prefix still works: the modules are found relative to the executable.
mv "$PREFIX" "$WORK/moved"
"$WORK/moved/$bindir/quartic-report" run a.yaml -o out3 --quiet --format png,mp4 ||
    fail "run from the moved prefix"
echo "installed command: ok ($qr, then moved)"
