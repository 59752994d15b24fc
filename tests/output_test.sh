#!/usr/bin/env bash
# Output targets of every kind (image/output_file.hpp): a symbolic link is followed and its file
# written, a FIFO, a character device and '-' are written straight through, every write error is
# one line and a non-zero exit, an existing file survives a failed write, no temporary file is left
# (also after SIGINT and SIGTERM), and writers running at once leave whole PNGs.
set -u
motorka=$1
dir=$(mktemp -d)
cleanup() { [ -n "${mounted:-}" ] && umount "$dir/small" 2>/dev/null; rm -rf "$dir"; }
trap cleanup EXIT
export XDG_CACHE_HOME="$dir/cache"
fail() { echo "FAIL: $*"; exit 1; }
skip() { echo "skipped: $*"; }
render() { "$motorka" render --scene slice --tess 8 "$@"; }
is_png() { [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
no_temps() { ! find "$1" -name '.*.tmp' | grep -q . || { find "$1" -name '.*.tmp'; fail "$2: a temporary file was left"; }; }
one_line_error() {  # one_line_error WHAT: the last command's stderr ($dir/err) is one line
  [ "$(wc -l <"$dir/err")" -eq 1 ] || { cat "$dir/err"; fail "$1: not one line on stderr"; }
}

render --size 40x30 --out "$dir/reference.png" >/dev/null || fail "plain render"

# A symbolic link (relative, through a second link) is followed; the links stay links.
mkdir -p "$dir/real" "$dir/links"
echo old >"$dir/real/target.png"
chmod 640 "$dir/real/target.png"
ln -s ../real/target.png "$dir/links/hop.png"
ln -s hop.png "$dir/links/out.png"
render --size 40x30 --out "$dir/links/out.png" >/dev/null || fail "render to a link"
[ -L "$dir/links/out.png" ] && [ -L "$dir/links/hop.png" ] || fail "a link was replaced by a file"
cmp -s "$dir/real/target.png" "$dir/reference.png" || fail "the link's target was not written"
[ "$(stat -c %a "$dir/real/target.png")" = 640 ] || fail "the target's permissions changed"
ln -s ../real/new.png "$dir/links/dangling.png"
render --size 40x30 --out "$dir/links/dangling.png" >/dev/null || fail "render to a dangling link"
cmp -s "$dir/real/new.png" "$dir/reference.png" || fail "a dangling link's target was not created"
no_temps "$dir" "links"

# A FIFO: the reader gets the PNG, the FIFO stays a FIFO.
mkfifo "$dir/pipe.png"
cat "$dir/pipe.png" >"$dir/from_pipe.png" &
reader=$!
render --size 40x30 --out "$dir/pipe.png" >/dev/null || fail "render to a FIFO"
wait $reader
[ -p "$dir/pipe.png" ] || fail "the FIFO was replaced"
cmp -s "$dir/from_pipe.png" "$dir/reference.png" || fail "the FIFO's reader did not get the PNG"

# Standard output, and a reader that closes the pipe early.
render --size 40x30 --out - >"$dir/stdout.png" 2>"$dir/err" || fail "render to -"
cmp -s "$dir/stdout.png" "$dir/reference.png" || fail "'-' did not write the PNG to stdout"
grep -q "wrote standard output" "$dir/err" || fail "with '-' the report should go to stderr"
render --size 2000x2000 --out - 2>"$dir/err" | head -c 16 >/dev/null
status=${PIPESTATUS[0]}
[ "$status" -ne 0 ] || fail "a closed pipe exited 0"
one_line_error "closed pipe"
grep -q "the reader closed the pipe" "$dir/err" || { cat "$dir/err"; fail "the closed pipe is not named"; }
render --frames 0:3 --size 40x30 --out - >"$dir/stream" 2>/dev/null || fail "--frames to -"
[ "$(grep -c IEND "$dir/stream")" -eq 3 ] || fail "--frames to '-' should write three PNGs one after another"

# A character device is written through, not replaced.
if [ "$(id -u)" -eq 0 ] && mknod "$dir/null" c 1 3 2>/dev/null; then
  render --size 40x30 --out "$dir/null" >/dev/null || fail "render to a character device"
  [ -c "$dir/null" ] || fail "the character device was replaced by a file"
else
  skip "a character device of our own needs root (mknod)"
fi

# A folder in the way, and a missing folder: one line each, nothing written.
render --size 8x8 --out "$dir/real" >/dev/null 2>"$dir/err" && fail "render to a folder exited 0"
one_line_error "folder"
grep -q "it is a folder" "$dir/err" || fail "the folder error does not say so"

# No space: a 64 KiB tmpfs. The old file stays as it was and no temporary file is left.
mkdir -p "$dir/small"
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=64k tmpfs "$dir/small" 2>/dev/null; then
  mounted=1
  echo "the old file" >"$dir/small/frame.png"
  render --size 1200x1200 --out "$dir/small/frame.png" >/dev/null 2>"$dir/err" && fail "a full disk exited 0"
  one_line_error "no space"
  grep -q "No space left on device" "$dir/err" || { cat "$dir/err"; fail "no space is not named"; }
  [ "$(cat "$dir/small/frame.png")" = "the old file" ] || fail "a failed write changed the existing file"
  no_temps "$dir/small" "no space"
  umount "$dir/small" && mounted=
else
  skip "no space: mounting a small tmpfs needs root"
fi

# SIGINT and SIGTERM in the middle of a sequence leave no temporary file.
for signal in INT TERM INT; do
  rm -rf "$dir/seq" && mkdir "$dir/seq"
  # Started directly (not through a function) so that $! is motorka itself. Background jobs start
  # with SIGINT ignored; motorka installs its own handler all the same.
  "$motorka" render --scene slice --tess 8 --size 320x240 --frames 0:100000 --out "$dir/seq/f_%06d.png" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 200); do [ "$(ls "$dir/seq" | wc -l)" -ge 3 ] && break; sleep 0.05; done
  kill -$signal $pid
  wait $pid && fail "SIG$signal: the render exited 0"
  [ "$(ls "$dir/seq" | wc -l)" -ge 3 ] || fail "SIG$signal: the sequence never started"
  no_temps "$dir/seq" "SIG$signal"
  for f in "$dir"/seq/f_*.png; do is_png "$f" || fail "SIG$signal left a broken frame $f"; done
done

# Two renders of the same path at once leave one whole PNG, never a mix.
render --size 160x120 --shading gouraud --out "$dir/a.png" >/dev/null
render --size 160x120 --shading npr --out "$dir/b.png" >/dev/null
for round in 1 2 3 4 5; do
  render --size 160x120 --shading gouraud --out "$dir/both.png" >/dev/null &
  render --size 160x120 --shading npr --out "$dir/both.png" >/dev/null &
  wait
  cmp -s "$dir/both.png" "$dir/a.png" || cmp -s "$dir/both.png" "$dir/b.png" || fail "round $round: a mixed or broken PNG"
done
no_temps "$dir" "concurrent writers"

# --frames on disjoint ranges into one folder at once give the frames of one run.
mkdir -p "$dir/one" "$dir/split"
render --size 64x48 --frames 0:12 --out "$dir/one/f_%03d.png" >/dev/null 2>&1 || fail "sequence"
render --size 64x48 --frames 0:6 --out "$dir/split/f_%03d.png" >/dev/null 2>&1 &
render --size 64x48 --frames 6:12 --out "$dir/split/f_%03d.png" >/dev/null 2>&1 &
wait
for f in "$dir"/one/*.png; do cmp -s "$f" "$dir/split/$(basename "$f")" || fail "disjoint ranges: $(basename "$f") differs"; done
[ "$(ls "$dir/split" | wc -l)" -eq 12 ] || fail "disjoint ranges: not 12 frames"

# bench --out writes whole files too.
"$motorka" bench --quick --scenes sphere --modes phong --tessellations 4 --frames 2 --warm-up 0 --rounds 1 \
  --out "$dir/bench" >/dev/null 2>&1 || fail "bench --out"
for f in results.csv results.json results.md engine_costs.json; do [ -s "$dir/bench/$f" ] || fail "bench wrote no $f"; done
no_temps "$dir/bench" "bench"
echo "output: all checks passed"
