#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Debian packages made by CPack (what `make package` runs), checked without installing
# them (cmake/package.cmake): the four packages and their control fields; Depends covering
# the Debian package of every library that an ELF file needs (the dlopened modules' libOSMesa
# and libav* included: found here with objdump and dpkg -S, independently of
# dpkg-shlibdeps); their files, which together are the install at prefix /usr plus each
# package's copyright, changelogs and overrides; libquartic0's ldconfig trigger and shlibs
# file and no maintainer script; `lintian --pedantic` with no E: or W: line; and the same
# bytes from a second run at another time (umask 022, as make package).
#   test_package.sh BUILD_DIR VERSION BINDIR MODULEDIR DATADIR MANDIR INCLUDEDIR LIBDIR
build=$1 version=$2 bindir=$3 moduledir=$4 datadir=$5 mandir=$6 includedir=$7 libdir=$8
. "$(dirname "$0")/common.sh"
arch=$(dpkg --print-architecture)
debversion=$version-1
packages="libquartic0 libquartic-dev quartic-report"
python_module=$(cd "$build/python" 2>/dev/null && ls quartic.*.so 2>/dev/null || true)
[ -n "$python_module" ] && packages="$packages python3-quartic"
export SOURCE_DATE_EPOCH=1700000000
umask 022  # as make package sets it: CPack gives its control members the umask's modes
pack() {
    cpack -G DEB -B "$1" --config "$build/CPackConfig.cmake" >"$WORK/cpack.log" ||
        { cat "$WORK/cpack.log" >&2; fail "cpack"; }
}
pack "$WORK/cpack"
deb() { echo "$WORK/cpack/$1_${debversion}_$arch.deb"; }
for p in $packages; do [ -f "$(deb "$p")" ] || fail "no $(deb "$p"): $(ls "$WORK/cpack")"; done
[ "$(cd "$WORK/cpack" && ls ./*.deb | wc -l)" -eq "$(wc -w <<<"$packages")" ] ||
    fail "other packages than $packages: $(ls "$WORK/cpack")"

field() { dpkg-deb -f "$(deb "$1")" "$2"; }
depends_of() { field "$1" Depends | tr ',' '\n' | sed 's/^ *//; s/ .*//'; }
for p in $packages; do
    [ "$(field "$p" Package)" = "$p" ] || fail "Package: $(field "$p" Package)"
    [ "$(field "$p" Version)" = "$debversion" ] || fail "$p Version: $(field "$p" Version)"
    [ "$(field "$p" Architecture)" = "$arch" ] || fail "$p Architecture: $(field "$p" Architecture)"
    [ "$(field "$p" Source)" = quartic-report ] || fail "$p Source: $(field "$p" Source)"
    grep -q '@localhost' <<<"$(field "$p" Maintainer)" && fail "$p Maintainer: $(field "$p" Maintainer)"
    dpkg-deb -x "$(deb "$p")" "$WORK/root-$p"
    dpkg-deb -e "$(deb "$p")" "$WORK/control-$p"
    for f in copyright changelog.Debian.gz changelog.gz; do
        [ -f "$WORK/root-$p/usr/share/doc/$p/$f" ] || fail "$p lacks /usr/share/doc/$p/$f"
    done
    for script in preinst postinst prerm postrm; do
        [ ! -e "$WORK/control-$p/$script" ] || fail "$p has a $script script"
    done
done
grep -qxF "libquartic0 (= $debversion)" <<<"$(field libquartic-dev Depends | tr ',' '\n' | sed 's/^ *//')" ||
    fail "libquartic-dev Depends: $(field libquartic-dev Depends)"
[ "$(cat "$WORK/control-libquartic0/triggers")" = "activate-noawait ldconfig" ] ||
    fail "libquartic0's triggers: $(cat "$WORK/control-libquartic0/triggers")"
soname=$(objdump -p "$WORK/root-libquartic0/usr/$libdir/libquartic.so.$version" |
    awk '$1 == "SONAME" && s == "" { s = $2 } END { print s }')
[ -n "$soname" ] || fail "libquartic0 holds no library with a SONAME"
[ -L "$WORK/root-libquartic0/usr/$libdir/$soname" ] || fail "libquartic0 lacks the link $soname"
[ -L "$WORK/root-libquartic-dev/usr/$libdir/libquartic.so" ] || fail "libquartic-dev lacks libquartic.so"
so=${soname#libquartic.so.}
[ "$(cat "$WORK/control-libquartic0/shlibs")" = "libquartic $so libquartic0 (>= $version)" ] ||
    fail "libquartic0's shlibs: $(cat "$WORK/control-libquartic0/shlibs")"

# The packages' files together: the install at /usr, and each package's own documents.
cmake -E env DESTDIR="$WORK/stage" cmake --install "$build" --prefix /usr >/dev/null
expected=$( (cd "$WORK/stage" && find . ! -type d)
    for p in $packages; do
        printf './usr/share/doc/%s/%s\n' "$p" copyright "$p" changelog.Debian.gz "$p" changelog.gz
        echo "./usr/share/lintian/overrides/$p"
    done | sort -u)
expected=$(sort <<<"$expected")
listed=$(for p in $packages; do dpkg-deb -c "$(deb "$p")" | awk '$1 !~ /^d/ { print $6 }'; done | sort)
[ "$listed" = "$expected" ] ||
    fail "the packages' files are not the install's: $(diff <(echo "$listed") <(echo "$expected"))"
in_package() { grep -qxF "./usr/$2" <<<"$(dpkg-deb -c "$(deb "$1")" | awk '{ print $6 }')" ||
    fail "$1 lacks /usr/$2"; }
for f in "$bindir/quartic-report" "$moduledir/quartic_render3d_gl.so" \
         "$moduledir/quartic_video_mp4.so" "$datadir/paper-style.yaml" "$datadir/SCHEMA.md" \
         "$datadir/README.md" "$datadir/starter-validation.yaml" "$mandir/man1/quartic-report.1.gz" \
         share/bash-completion/completions/quartic-report share/zsh/vendor-completions/_quartic-report; do
    in_package quartic-report "$f"
done
for f in "$includedir/quartic/core/spectral.hpp" "$libdir/libquartic.so" \
         "$libdir/cmake/quartic/quartic-config.cmake" \
         "$libdir/cmake/quartic/quartic-config-version.cmake" "$libdir/pkgconfig/quartic.pc"; do
    in_package libquartic-dev "$f"
done
[ -z "$python_module" ] || in_package python3-quartic "lib/python3/dist-packages/$python_module"

# Every library an ELF file of a package needs, by its Debian package, in its Depends.
needed=0
for p in $packages; do
    depends=$(depends_of "$p")
    while read -r elf; do
        for lib in $(objdump -p "$elf" | awk '$1 == "NEEDED" { print $2 }'); do
            path=$(ldconfig -p | awk -v l="$lib" '$1 == l && p == "" { p = $NF } END { print p }')
            [ -n "$path" ] || fail "$elf needs $lib, which this machine does not have"
            # dpkg knows a library by the path its package installed (/lib or /usr/lib).
            owner=$({ dpkg -S "$path" || dpkg -S "$(realpath "$path")"; } 2>/dev/null |
                awk -F: 'NR == 1 { print $1 }')
            [ -n "$owner" ] || fail "no Debian package holds $path ($lib of $elf)"
            grep -qxF "$owner" <<<"$depends" || fail "$p's Depends lacks $owner ($lib of $elf)"
            needed=$((needed + 1))
        done
    done < <(find "$WORK/root-$p" -type f -exec sh -c 'head -c 4 "$1" | grep -q ELF' _ {} \; -print)
done
for d in libosmesa6 libavcodec59 libcairo2 fonts-dejavu-core; do
    grep -qxF "$d" <<<"$(depends_of quartic-report)" || fail "quartic-report Depends lacks $d"
done
if [ -n "$python_module" ]; then
    depends=$(field python3-quartic Depends)
    for d in python3-numpy "quartic-report (= $debversion)" \
             "python3 (>= $(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])'))"; do
        grep -qF "$d" <<<"$depends" || fail "python3-quartic Depends lacks $d: $depends"
    done
fi

# lintian: no error and no warning (overrides carry their reason in the package).
for p in $packages; do
    lintian --pedantic --fail-on none "$(deb "$p")" >"$WORK/lintian-$p.txt" 2>&1 ||
        { cat "$WORK/lintian-$p.txt" >&2; fail "lintian could not check $p"; }
    sed "s/^/lintian $p: /" "$WORK/lintian-$p.txt"
    grep -qE '^[EW]: ' "$WORK/lintian-$p.txt" && fail "lintian reports errors or warnings on $p"
done

# Reproducible: a second run, a second later, gives the same bytes.
sleep 1
pack "$WORK/again"
for p in $packages; do
    cmp "$(deb "$p")" "$WORK/again/$(basename "$(deb "$p")")" || fail "$p differs between two runs"
done
echo "packages: ok ($packages; $needed libraries needed, each in its package's Depends)"
