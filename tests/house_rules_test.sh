#!/usr/bin/env bash
# The house's rules, which docs/architecture.md states: the size limits (tools/code_size.sh, which
# must also catch what breaks them) and a repository that stands alone (no path outside it).
set -u
root=$1
fail() { echo "FAIL: $*"; exit 1; }
out=$(bash "$root/tools/code_size.sh" "$root") || fail "over the limits:"$'\n'"$out"
echo "$out"

# The check sees a long file, a long engine function and a long README in a tree of its own.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/engine/geometry" "$tmp/app"
{
  echo "namespace motorka {"
  echo "int longFunction(int x) {"
  for i in $(seq 1 80); do echo "  x += $i;"; done
  echo "  return x;"
  echo "}"
  echo "int shortFunction() { return 1; }"
  echo "}"
} > "$tmp/engine/geometry/long.cpp"
for i in $(seq 1 601); do echo "// $i"; done > "$tmp/app/long.hpp"
for i in $(seq 1 201); do echo "line $i"; done > "$tmp/README.md"
report=$(bash "$root/tools/code_size.sh" "$tmp") && fail "code_size.sh passed a tree over its limits"
grep -q "engine/geometry/long.cpp:2: longFunction is 83 lines (limit 80)" <<<"$report" || fail "no long function in: $report"
grep -q "shortFunction" <<<"$report" && fail "a short function reported: $report"
grep -q "app/long.hpp: 601 lines" <<<"$report" || fail "no long file in: $report"
grep -q "README.md: 201 lines" <<<"$report" || fail "no long README in: $report"

# Standing alone: nothing in the repository points into the directory beside it.
hits=$(cd "$root" && grep -rIn --exclude-dir='build*' --exclude-dir=.git 'SEED\.md\|\.\./shared\|shared/peer\|shared/DESIGN' . |
  grep -v '^\./tests/house_rules_test.sh:')
[ -z "$hits" ] || fail "references outside the repository:"$'\n'"$hits"
echo "house rules: held"
