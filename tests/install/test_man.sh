#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The installed man page (gzipped): groff and man render it without a warning, and it names every
# subcommand that the installed command's --help lists, every kind of `new`, the exit
# statuses 0, 1, 2, 3, and has AUTHORS and COPYRIGHT.
#   test_man.sh BUILD_DIR BINDIR MANDIR
build=$1 bindir=$2 mandir=$3
. "$(dirname "$0")/common.sh"
install_prefix "$build"
page=$PREFIX/$mandir/man1/quartic-report.1.gz
[ -f "$page" ] || fail "no $page"
gzip -t "$page" || fail "$page is no gzip file"

warnings=$(zcat "$page" | groff -man -Tutf8 -ww -z 2>&1) || fail "groff failed: $warnings"
[ -z "$warnings" ] || fail "groff warns: $warnings"
text=$(MANWIDTH=80 man --warnings -l "$page" 2>"$WORK/man.err") || fail "man -l failed"
[ ! -s "$WORK/man.err" ] || fail "man warns: $(cat "$WORK/man.err")"

# The subcommands: the lines under "Subcommands:" of --help, up to the next blank line.
subcommands=$("$PREFIX/$bindir/quartic-report" --help |
    awk '/^Subcommands:/ { on = 1; next } /^$/ { on = 0 } on { print $1 }')
[ -n "$subcommands" ] || fail "--help lists no subcommand"
section() { awk -v s="$1" '/^[A-Z]/ { on = ($0 == s); next } on' <<<"$text"; }
commands=$(section COMMANDS)
for c in $subcommands; do
    grep -qE "^ {7}$c( |$)" <<<"$commands" || fail "COMMANDS does not describe '$c'"
    grep -qE "quartic-report $c( |$)" <<<"$(section SYNOPSIS)" || fail "SYNOPSIS lacks '$c'"
done
# The kinds `new` knows, from its --help footer "Kinds: a, b, c."
kinds=$("$PREFIX/$bindir/quartic-report" new --help | sed -n 's/^Kinds: //p' | tr -d ',.')
[ -n "$kinds" ] || fail "new --help lists no kind"
described=$(tr -s ' \n' ' ' <<<"$commands")
for k in $kinds; do
    grep -qE "[ ,]$k[,.]" <<<"$described" || fail "COMMANDS does not list the kind '$k' under new"
done
for s in AUTHORS COPYRIGHT; do grep -qx "$s" <<<"$text" || fail "no $s section"; done
statuses=$(section "EXIT STATUS")
for s in 0 1 2 3; do
    grep -qE "^ {7}$s( |$)" <<<"$statuses" || fail "EXIT STATUS does not describe $s"
done
echo "man page: ok ($(wc -w <<<"$subcommands") subcommands)"
