#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The shell completions (cli/completion.hpp): the build's scripts are what the command
# prints; bash completes every subcommand of --help, every flag each subcommand's --help
# lists, new's kinds, --format's formats, directories for -o/--output and experiment files
# for run; zsh parses its script, which names every subcommand and flag.
#   test_completion.sh QUARTIC_REPORT COMPLETIONS_DIR
set -euo pipefail
qr=$1 dir=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d /tmp/quartic-completion.XXXXXX)
trap 'rm -rf "$work"' EXIT

cmp -s <("$qr" --completion bash) "$dir/quartic-report" || fail "$dir/quartic-report is stale"
cmp -s <("$qr" --completion zsh) "$dir/_quartic-report" || fail "$dir/_quartic-report is stale"
# refused MESSAGE ARG...: exit 2, MESSAGE on stderr, nothing on stdout.
refused() {
    local message=$1 status
    shift
    set +e
    "$qr" "$@" >"$work/out" 2>"$work/err"
    status=$?
    set -e
    [ $status -eq 2 ] || fail "$*: exit $status"
    [ "$(cat "$work/err")" = "quartic-report: $message" ] || fail "$*: $(cat "$work/err")"
    [ ! -s "$work/out" ] || fail "$*: wrote to stdout"
}
refused "--completion: expected bash or zsh, got 'fish'" --completion fish
refused "--completion: expected bash or zsh, got nothing" --completion
refused "--completion: expected one shell, bash or zsh, got 2 words: 'bash zsh'" \
    --completion bash zsh
refused "--completion: expected one shell, bash or zsh, got 3 words: 'bash -o x'" \
    --completion bash -o x

# shellcheck disable=SC1090
source "$dir/quartic-report"
complete -p quartic-report >/dev/null || fail "the script registers no completion"
# The completions of the last word: comp WORD... (the command first).
comp() {
    COMP_WORDS=("$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _quartic_report
    printf '%s\n' "${COMPREPLY[@]}" | sort
}
has() { grep -qxF -- "$2" <<<"$1" || fail "'$3' does not offer '$2' (offers: $(echo $1))"; }

subcommands=$("$qr" --help | awk '/^Subcommands:/ { on = 1; next } /^$/ { on = 0 } on { print $1 }')
[ -n "$subcommands" ] || fail "--help lists no subcommand"
top=$(comp quartic-report "")
for s in $subcommands --help --version; do has "$top" "$s" "quartic-report <TAB>"; done
for s in $subcommands; do
    offered=$(comp quartic-report "$s" --)
    for f in $("$qr" "$s" --help | sed -nE 's/^ +(-[a-z],)?(--[a-z0-9-]+).*/\2/p' | sort -u); do
        has "$offered" "$f" "quartic-report $s --<TAB>"
    done
done
has "$(comp quartic-report run --o)" --output "quartic-report run --o<TAB>"
kinds=$("$qr" new --help | sed -n 's/^Kinds: //p' | tr -d ',.')
[ -n "$kinds" ] || fail "new --help lists no kind"
offered=$(comp quartic-report new "")
for k in $kinds; do has "$offered" "$k" "quartic-report new <TAB>"; done
[ "$(comp quartic-report run x.yaml --format "")" = "$(printf '%s\n' gif mp4 pdf png svg)" ] ||
    fail "--format <TAB>: $(comp quartic-report run x.yaml --format "")"

cd "$work"
mkdir figs && touch a.yaml b.txt c.png
[ "$(comp quartic-report run -o "")" = figs ] || fail "run -o <TAB>: $(comp quartic-report run -o "")"
[ "$(comp quartic-report run --output "")" = figs ] || fail "run --output <TAB>"
[ "$(comp quartic-report run "")" = "$(printf '%s\n' a.yaml figs)" ] ||
    fail "run <TAB>: $(comp quartic-report run "")"
[ "$(comp quartic-report recipe "")" = "$(printf '%s\n' c.png figs)" ] ||
    fail "recipe <TAB>: $(comp quartic-report recipe "")"
[ -z "$(comp quartic-report params --sigma "")" ] || fail "params --sigma <TAB> offers words"

if command -v zsh >/dev/null; then
    zsh -n "$dir/_quartic-report" || fail "zsh cannot parse $dir/_quartic-report"
    for s in $subcommands; do
        grep -qE "^ +'$s:" "$dir/_quartic-report" || fail "the zsh script lacks '$s'"
        for f in $("$qr" "$s" --help | sed -nE 's/^ +(-[a-z],)?(--[a-z0-9-]+).*/\2/p' | sort -u); do
            grep -qE -- "[{' ,]$f[[,}]" "$dir/_quartic-report" || fail "the zsh script lacks $s $f"
        done
    done
else
    echo "zsh is not installed: its script was not parsed" >&2
fi
echo "completions: ok"
