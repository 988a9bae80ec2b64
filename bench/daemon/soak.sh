#!/usr/bin/env bash
# Runs jointd for SECONDS (default 60) on the in-process PUMA 560 (or, with --udp, against
# jointsim in its own process over udp://127.0.0.1) while jointctl moves the arm back and forth
# over DDS, then prints the loop's statistics line (cycles, overruns, wake-up latency p50 / p99 /
# p99.9 / max, max compute) and how many moves finished. Run it with nothing else compiling:
#   flock /tmp/jointd-build.lock bench/daemon/soak.sh 60 [--udp]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${JOINTD_BUILD_DIR:-$root/build}/bin
seconds=${1:-60}
domain=$((150 + RANDOM % 50))
log=$(mktemp)
sim=
if [ "${2:-}" = "--udp" ]; then
  "$bin/jointsim" --config "$root/config/robots/puma560.yaml" --rt-priority 70 --quiet 2>/dev/null &
  sim=$!
  sleep 0.5
  "$bin/jointd" --config puma560 --dds-domain "$domain" --duration "$seconds" 2>"$log" &
else
  "$bin/jointd" --dds-domain "$domain" --duration "$seconds" 2>"$log" &
fi
jd=$!
trap 'kill $jd ${sim:-} 2>/dev/null || true' EXIT
for _ in $(seq 100); do grep -q "real-time thread" "$log" && break; sleep 0.1; done
"$bin/jointctl" enable --dds-domain "$domain" >/dev/null
moves=0
while kill -0 "$jd" 2>/dev/null; do
  for q in "0.8,-0.6,0.9,0.5,-0.5,0.7" "-0.8,0.2,-0.3,-0.5,0.5,-0.7"; do
    "$bin/jointctl" move --positions "$q" --wait --dds-domain "$domain" --timeout 10 >/dev/null 2>&1 &&
      moves=$((moves + 1)) || true
  done
done
wait "$jd" || true
grep "real-time thread" "$log"
grep "stopped after" "$log"
grep -E " fault |late cycle" "$log" | head -8 || true
echo "moves finished: $moves, faults: $(grep -c ' fault ' "$log" || true)"
