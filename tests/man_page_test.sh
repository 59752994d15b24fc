#!/usr/bin/env bash
# The manual page (help2man, at build time) as `man` shows it: every subcommand and every option
# that `motorka --help` and each subcommand's --help list is on it.
set -u
motorka=$1 page=$2
fail() { echo "FAIL: $*"; exit 1; }
[ -s "$page" ] || fail "no manual page at $page"
text=$(MANWIDTH=200 man -l "$page" 2>/dev/null) || fail "man -l $page"
checked=0
for command in "" render demo bench compare check; do
  help=$("$motorka" $command --help) || fail "motorka $command --help"
  if [ -n "$command" ]; then
    grep -q "COMMAND: ${command^^}" <<<"$text" || fail "the page has no section for '$command'"
  fi
  for option in $(grep -oE -- '--[a-z][a-z0-9-]*' <<<"$help" | sort -u); do
    grep -qF -- "$option" <<<"$text" || fail "'motorka $command $option' is not on the manual page"
    checked=$((checked + 1))
  done
done
[ "$checked" -gt 40 ] || fail "only $checked options found in the --help texts"
echo "man page: $checked options of 6 commands, all on the page"
