#!/usr/bin/env bash
# The house's size limits, checked: no file in engine/ or app/ over 600 lines, no function in
# engine/ over 80 lines and none in app/ over 100, README.md at most 200 lines. A function's length
# is counted by Universal Ctags: from the line that names it to its closing brace, both included
# (a lambda counts within the function that holds it). Prints what is over and exits 1 if any is.
#   bash tools/code_size.sh [repository root]   (default: this script's repository)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
command -v ctags >/dev/null || { echo "code_size: needs Universal Ctags (Debian: universal-ctags)" >&2; exit 2; }
over=0

while read -r lines file; do
  [ "$file" = total ] && continue
  if [ "$lines" -gt 600 ]; then echo "$file: $lines lines (limit 600)"; over=1; fi
done < <(find engine app \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print0 | xargs -0 wc -l)

for dir in engine app; do
  limit=80; [ "$dir" = app ] && limit=100
  report=$(ctags -R --languages=C++ --kinds-C++=f --fields=+ne -o - "$dir" |
    awk -F'\t' -v limit="$limit" '{
      line = ""; end = ""
      for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) line = substr($i, 6); if ($i ~ /^end:/) end = substr($i, 5) }
      if (end != "" && end - line + 1 > limit) printf "%s:%s: %s is %d lines (limit %d)\n", $2, line, $1, end - line + 1, limit
    }')
  if [ -n "$report" ]; then echo "$report"; over=1; fi
done

readme=$(wc -l < README.md)
if [ "$readme" -gt 200 ]; then echo "README.md: $readme lines (limit 200)"; over=1; fi

functions=$(ctags -R --languages=C++ --kinds-C++=f -o - engine app | wc -l)
[ "$over" -eq 0 ] && echo "code_size: within the limits ($functions functions in engine/ and app/, README.md $readme lines)"
exit "$over"
