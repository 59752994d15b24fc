#!/usr/bin/env bash
# The command line as a user meets it: help, version, clear one-line errors, a real PNG.
set -u
motorka=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$motorka" --help | grep -q 'render' || fail "--help does not list render"
"$motorka" render --help | grep -q -- '--size' || fail "render --help does not list --size"
"$motorka" --version | grep -qE '^motorka [0-9]+\.[0-9]+\.[0-9]+$' || fail "--version"

expect_error() {  # expect_error WHAT ARGS...: non-zero exit, exactly one line on stderr, no stdout
  local what=$1; shift
  "$motorka" "$@" >"$dir/out" 2>"$dir/err" && fail "$what: exit 0"
  [ "$(wc -l <"$dir/err")" -eq 1 ] || { cat "$dir/err"; fail "$what: not one line on stderr"; }
  grep -q '^motorka: error: ' "$dir/err" || fail "$what: message does not start with 'motorka: error: '"
  [ -s "$dir/out" ] && fail "$what: wrote to stdout"
  return 0
}
expect_error "unknown option" render --bogus
expect_error "no subcommand"
expect_error "size 0" render --size 0x10 --out "$dir/a.png"
expect_error "negative size" render --size -4x10 --out "$dir/a.png"
expect_error "huge size" render --size 100000x10 --out "$dir/a.png"
expect_error "not a size" render --size big --out "$dir/a.png"
expect_error "unwritable path" render --size 8x8 --out "$dir/no/such/dir/a.png"
expect_error "missing device" --device no-such-gpu render --size 8x8 --out "$dir/a.png"
[ -e "$dir/a.png" ] && fail "a failed render left an output file"

MOTORKA_VALIDATION=1 "$motorka" render --size 333x199 --out "$dir/slice.png" >"$dir/out" 2>"$dir/err" \
  || { cat "$dir/err"; fail "render failed"; }
[ -s "$dir/err" ] && { cat "$dir/err"; fail "render printed on stderr (validation messages?)"; }
grep -q "slice.png" "$dir/out" || fail "render does not say where it wrote"
header=$(od -An -tx1 -N24 "$dir/slice.png" | tr -d ' \n')
[ "${header:0:16}" = "89504e470d0a1a0a" ] || fail "not a PNG"
[ "$((16#${header:32:8}))x$((16#${header:40:8}))" = "333x199" ] || fail "PNG size is not 333x199"
ls "$dir" | grep -q tmp && fail "a temporary file was left behind"
echo "cli: all checks passed"
