#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Debian package made by CPack (what `make package` runs), checked without installing
# it: its name and control fields, Depends covering the Debian package of every library
# that an ELF file in it needs (the dlopened modules' libOSMesa and libav* included: found
# here with objdump and dpkg -S, independently of dpkg-shlibdeps), and its file list, which
# is the install at prefix /usr and holds the command, modules, data, man page and library.
#   test_package.sh BUILD_DIR VERSION BINDIR MODULEDIR DATADIR MANDIR INCLUDEDIR LIBDIR
build=$1 version=$2 bindir=$3 moduledir=$4 datadir=$5 mandir=$6 includedir=$7 libdir=$8
. "$(dirname "$0")/common.sh"
arch=$(dpkg --print-architecture)
cpack -G DEB -B "$WORK/cpack" --config "$build/CPackConfig.cmake" >"$WORK/cpack.log" ||
    { cat "$WORK/cpack.log" >&2; fail "cpack"; }
deb=$WORK/cpack/quartic-report_${version}_$arch.deb
[ -f "$deb" ] || fail "no $deb: $(ls "$WORK/cpack")"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = quartic-report ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version)"
[ "$(field Architecture)" = "$arch" ] || fail "Architecture: $(field Architecture)"
depends=$(field Depends | tr ',' '\n' | sed 's/^ *//; s/ .*//')
dpkg-deb -I "$deb" >/dev/null || fail "dpkg-deb -I"

# The package's files against an install of the same build at /usr.
cmake -E env DESTDIR="$WORK/stage" cmake --install "$build" --prefix /usr >/dev/null
expected=$(cd "$WORK/stage" && find . ! -type d | sort)
listed=$(dpkg-deb -c "$deb" | awk '$1 !~ /^d/ { print $6 }' | sort)
[ "$listed" = "$expected" ] ||
    fail "the package's files are not the install's: $(diff <(echo "$listed") <(echo "$expected"))"
for f in "$bindir/quartic-report" "$moduledir/quartic_render3d_gl.so" \
         "$moduledir/quartic_video_mp4.so" "$datadir/paper-style.yaml" "$datadir/SCHEMA.md" \
         "$datadir/README.md" "$datadir/starter-validation.yaml" "$mandir/man1/quartic-report.1.gz" \
         "$includedir/quartic/core/spectral.hpp" "$libdir/libquartic.so" \
         "$libdir/cmake/quartic/quartic-config.cmake" \
         "$libdir/cmake/quartic/quartic-config-version.cmake" "$libdir/pkgconfig/quartic.pc"; do
    grep -qxF "./usr/$f" <<<"$listed" || fail "the package lacks /usr/$f"
done

# Every library an ELF file of the package needs, by its Debian package.
dpkg-deb -x "$deb" "$WORK/root"
needed=0
while read -r elf; do
    for lib in $(objdump -p "$elf" | awk '$1 == "NEEDED" { print $2 }'); do
        [ -e "$WORK/root/usr/$libdir/$lib" ] && continue  # libquartic itself
        path=$(ldconfig -p | awk -v l="$lib" '$1 == l && p == "" { p = $NF } END { print p }')
        [ -n "$path" ] || fail "$elf needs $lib, which this machine does not have"
        # dpkg knows a library by the path its package installed (/lib or /usr/lib).
        owner=$({ dpkg -S "$path" || dpkg -S "$(realpath "$path")"; } 2>/dev/null |
            awk -F: 'NR == 1 { print $1 }')
        [ -n "$owner" ] || fail "no Debian package holds $path ($lib of $elf)"
        grep -qxF "$owner" <<<"$depends" || fail "Depends lacks $owner ($lib of $elf)"
        needed=$((needed + 1))
    done
done < <(find "$WORK/root" -type f -exec sh -c 'head -c 4 "$1" | grep -q ELF' _ {} \; -print)
for p in libosmesa6 libavcodec59 libcairo2 fonts-dejavu-core; do
    grep -qxF "$p" <<<"$depends" || fail "Depends lacks $p: $(field Depends)"
done
# The Python module, when built, is there for Debian's python3, with numpy recommended.
if grep -q '^\./usr/lib/python3/dist-packages/quartic\..*\.so$' <<<"$listed"; then
    recommends=$(field Recommends)
    for p in python3-numpy "python3 (>= $(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])'))"; do
        grep -qF "$p" <<<"$recommends" || fail "Recommends lacks $p: $recommends"
    done
fi
echo "package: ok ($deb; $needed libraries needed, Depends: $(field Depends))"
