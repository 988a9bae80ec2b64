#!/usr/bin/env bash
# The textbook's Cartesian moves with jointd and jointctl, on the in-process rig
# (docs/cartesian.md):
#  1. The arc welder's semicircle of the torch (ch. 4 §5.7). Centre (1.05, 0, 0.6) m, radius
#     0.3 m, 0.3 m/s, on the flexible-joint arm. It runs once with a trapezoidal speed profile
#     (0.6 m/s², the acceleration steps) and once jerk-limited (1.2 m/s² peak, 4.8 m/s³). Each
#     run is recorded every cycle and plotted.
#  2. The ISO 9283 cube diagonal on the PUMA 560, back and forth, with the corners reached.
# Writes into OUT (default: a new temporary directory): semicircle_{trapezoid,jerk_limited}.csv
# and .png, cube.json. It prints each run's ringing, measured from the recording: the
# following error less its 80 ms mean, the largest of any joint.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${JOINTD_BUILD_DIR:-$root/build}
[ -x "$build/bin/jointd" ] || "$root/scripts/build.sh" >/dev/null
jointctl="$build/bin/jointctl"
out=${1:-$(mktemp -d)}
mkdir -p "$out"
domain=${JOINTD_DEMO_DOMAIN:-$((140 + RANDOM % 50))}
say() { printf '\n\033[1m== %s\033[0m\n' "$*"; }
ctl() { "$jointctl" "$@" --dds-domain "$domain" --timeout 20; }
jd=
cleanup() {
  [ -n "$jd" ] && kill "$jd" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap cleanup EXIT

start_jointd() {  # robot
  "$build/bin/jointd" --config "$1" --in-process-rig --dds-domain "$domain" --rt-priority 0 \
    2>"$out/jointd_$1.log" &
  jd=$!
  for _ in $(seq 300); do grep -q "real-time thread" "$out/jointd_$1.log" && break; sleep 0.1; done
  grep -q "real-time thread" "$out/jointd_$1.log" || { cat "$out/jointd_$1.log"; exit 1; }
  ctl enable >/dev/null
}
stop_jointd() {
  kill "$jd"
  wait "$jd" || true
  jd=
}
# Records one move (its remaining words: a jointctl command) into $out/$name.csv.
record() {  # name, jointctl words...
  local name=$1
  shift
  ctl record --output "$out/$name.csv" --until finished 2>"$out/$name.record.log" >/dev/null &
  local rec=$!
  for _ in $(seq 200); do grep -q "recording" "$out/$name.record.log" && break; sleep 0.05; done
  ctl "$@" --wait >/dev/null
  wait "$rec"
  "$jointctl" plot "$out/$name.csv" --output "$out/$name.png" >/dev/null
}
ringing() {  # name
  python3 - "$out/$1.csv" <<'EOF'
import csv, sys
rows = list(csv.DictReader(row for row in open(sys.argv[1]) if not row.startswith("#")))
cols = [c for c in rows[0] if c.endswith(".following_error")]
t = [float(r["time"]) for r in rows]
dt = (t[-1] - t[0]) / (len(t) - 1)
w = max(1, round(0.08 / dt))
worst, where = 0.0, ""
for c in cols:
    e = [float(r[c]) for r in rows]
    for i in range(w // 2, len(e) - w // 2):
        d = abs(e[i] - sum(e[i - w // 2:i - w // 2 + w]) / w)
        if d > worst:
            worst, where = d, c.split(".")[0]
print("%.3e rad (%s), over %d cycles" % (worst, where, len(rows)))
EOF
}

say "The arc welder (config/robots/arcwelder5.yaml), its semicircle twice"
start_jointd arcwelder5
ctl move-linear --xyz 0.75,0,0.6 --speed 0.2 --wait >/dev/null
arc=(move-circular --via 1.05,0.3,0.6 --xyz 1.35,0,0.6 --speed 0.3)
record semicircle_trapezoid "${arc[@]}" --acceleration 0.6 --trapezoid
ctl move-linear --xyz 0.75,0,0.6 --speed 0.2 --wait >/dev/null
record semicircle_jerk_limited "${arc[@]}" --acceleration 1.2 --jerk 4.8
stop_jointd
printf 'trapezoid:     ringing %s\n' "$(ringing semicircle_trapezoid)"
printf 'jerk-limited:  ringing %s\n' "$(ringing semicircle_jerk_limited)"

say "The PUMA 560, the cube diagonal (ISO 9283: 80 % of a 0.3 m cube's diagonal), 3 cycles"
start_jointd puma560
ctl move --positions 0.2,-0.5,0.6,0.1,0.7,0.2 --wait >/dev/null
p1=0.33,0.13,-0.17
p5=0.57,0.37,0.07
ctl move-linear --xyz "$p1" --speed-scale 0.5 --wait >/dev/null
for _ in 1 2 3; do
  ctl move-linear --xyz "$p5" --wait >/dev/null
  ctl move-linear --xyz "$p1" --wait >/dev/null
done
ctl move-linear --xyz "$p5" --wait | tee "$out/cube.json"
stop_jointd
say "Files in $out"
ls "$out"
