#!/usr/bin/env bash
# scripts/book-moves.sh, the shipped example of the book's Cartesian moves, run whole: it exits
# 0, the jerk-limited semicircle rings less than the trapezoidal one in its own recordings, both
# recordings have a row per cycle (Python's csv module) and a plot, and the cube diagonal's last
# move finishes.
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
JOINTD_BUILD_DIR=$build JOINTD_DEMO_DOMAIN=$((190 + RANDOM % 40)) \
  "$src/scripts/book-moves.sh" "$work/out" >"$work/stdout" 2>"$work/stderr" ||
  { cat "$work/stdout" "$work/stderr"; fail "book-moves.sh failed"; }
cat "$work/stdout"
trap_ring=$(sed -n 's/^trapezoid: *ringing \([0-9.e+-]*\) rad.*/\1/p' "$work/stdout")
smooth_ring=$(sed -n 's/^jerk-limited: *ringing \([0-9.e+-]*\) rad.*/\1/p' "$work/stdout")
[ -n "$trap_ring" ] && [ -n "$smooth_ring" ] || fail "no ringing figures printed"
python3 - "$trap_ring" "$smooth_ring" "$work/out" <<'PY' || fail "figures or files wrong"
import csv, os, sys
trap, smooth, out = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
assert smooth < 0.8 * trap, (smooth, trap)
for name in ("semicircle_trapezoid", "semicircle_jerk_limited"):
    rows = list(csv.DictReader(open(os.path.join(out, name + ".csv"))))
    cycles = [int(r["cycle"]) for r in rows]
    assert cycles == list(range(cycles[0], cycles[0] + len(cycles))), name + ": a cycle missing"
    assert any(r["motion"] == "moving" for r in rows), name + ": no motion recorded"
    assert os.path.getsize(os.path.join(out, name + ".png")) > 10000, name + ".png"
PY
grep -q '"finished":true' "$work/out/cube.json" || fail "the cube diagonal did not finish"
echo "ok"
