#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# libquartic exports its documented API and nothing else (docs/design.md §1, "The
# library"): every dynamic symbol it defines is quartic::core's, none is core::detail's,
# Boost's or the standard library's, and every function and class the public headers mark
# QUARTIC_API is among them.
#   test_exports.sh LIBQUARTIC HEADER_DIR
set -euo pipefail
trap 'echo "FAIL: $0:$LINENO: $BASH_COMMAND" >&2' ERR
library=$1 headers=$2
fail() {
    echo "FAIL: $*" >&2
    exit 1
}
symbols=$(nm -DC --defined-only "$library" | cut -d' ' -f3-)
[ -n "$symbols" ] || fail "$library exports nothing"
own='^((typeinfo|typeinfo name|vtable) for )?quartic::core::'
if foreign=$(grep -Ev "$own" <<<"$symbols"); then
    fail "$library exports $(wc -l <<<"$foreign") symbols not of quartic::core:
$foreign"
fi
if internal=$(grep -E 'quartic::core::detail::|boost::' <<<"$symbols"); then
    fail "$library exports internals:
$internal"
fi
# What the headers mark: free functions (QUARTIC_API TYPE NAME(...) at namespace scope)
# and classes (class|struct QUARTIC_API NAME).
functions=$(sed -n -e "s://.*::" -e 's/^QUARTIC_API .*[ &*]\([A-Za-z_0-9]*\)(.*/\1/p' "$headers"/*.hpp | sort -u)
classes=$(sed -n 's/^\(class\|struct\) QUARTIC_API \([A-Za-z_0-9]*\).*/\2/p' "$headers"/*.hpp | sort -u)
[ -n "$functions" ] && [ -n "$classes" ] || fail "no QUARTIC_API declaration in $headers"
for name in $functions; do
    grep -Eq "^quartic::core::$name(\[abi:[a-z0-9]+\])?\(" <<<"$symbols" || fail "$name is marked but not exported"
done
for name in $classes; do
    grep -Eq "^(typeinfo for )?quartic::core::$name(::|$)" <<<"$symbols" ||
        fail "class $name is marked but none of it is exported"
done
echo "exports: ok ($(wc -l <<<"$symbols") symbols; $(wc -w <<<"$functions") functions and" \
    "$(wc -w <<<"$classes") classes marked)"
