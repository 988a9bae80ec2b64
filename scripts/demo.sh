#!/usr/bin/env bash
# Builds everything, starts the rig (jointsim: six simulated CiA 402 servo amplifiers with the
# PUMA 560's DC motors and arm dynamics) and the daemon (jointd) on a CAN bus carried over
# udp://127.0.0.1, moves the arm with jointctl over DDS (loopback only), shows what happened —
# status, events, a refused command, a quick stop and its reset, the CAN trace decoded by
# tshark — then the offline calculators on the shipped robots.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${JOINTD_BUILD_DIR:-$root/build}
"$root/scripts/build.sh" >/dev/null
jointctl="$build/bin/jointctl"
say() { printf '\n\033[1m== %s\033[0m\n' "$*"; }
show() { printf '$ %s\n' "$*"; "$@"; }

work=$(mktemp -d)
domain=${JOINTD_DEMO_DOMAIN:-$((40 + RANDOM % 50))}
cleanup() {
  [ -n "${jd:-}" ] && kill "$jd" 2>/dev/null || true
  [ -n "${sim:-}" ] && kill "$sim" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap cleanup EXIT
ctl() { "$jointctl" "$@" --dds-domain "$domain"; }
# The status, cut down to what a person reads: state, and per joint position / following error.
brief() {
  ctl status --count 1 | python3 -c '
import json, sys
s = json.loads(sys.stdin.readline())
print("state", s["state"], "motion", s["motion"], "fault", s["fault"])
for j in s["joints"]:
    print("  %-4s q = %+.4f rad   setpoint %+.4f   following error %+.2e   effort %+7.2f N m"
          % (j["name"], j["position"], j["setpoint_position"], j["following_error"], j["effort"]))
loop = s["loop"]
print("  loop: %d cycles, %d overruns, max wake-up latency %.0f us, max compute %.0f us"
      % (loop["cycles"], loop["overruns"], loop["max_latency_ns"] / 1e3, loop["max_exec_ns"] / 1e3))'
}

say "The rig: jointsim serves the PUMA 560's six drives on udp://127.0.0.1 (virtual time, SYNC-locked)"
"$build/bin/jointsim" --config "$root/config/robots/puma560.yaml" --rt-priority 70 2>"$work/jointsim.log" &
sim=$!
for _ in $(seq 100); do grep -q "jointsim: ready" "$work/jointsim.log" && break; sleep 0.1; done
cat "$work/jointsim.log"

say "The daemon: jointd boots the drives (NMT, SDO), runs the 250 Hz loop, DDS domain $domain"
"$build/bin/jointd" --config puma560 --dds-domain "$domain" --can-trace "$work/can0.pcap" \
  2>"$work/jointd.log" &
jd=$!
for _ in $(seq 200); do grep -q "real-time thread" "$work/jointd.log" && break; sleep 0.1; done
cat "$work/jointd.log"
brief

say "Enable, then a jerk-limited move through a waypoint, recorded cycle by cycle (jointctl record)"
show ctl enable
ctl record --output "$work/move.csv" --until finished 2>"$work/record.log" >"$work/record.json" &
rec=$!
for _ in $(seq 200); do grep -q "recording" "$work/record.log" && break; sleep 0.05; done
show ctl move --positions 0.6,-0.5,0.7,0.3,-0.4,0.5 --waypoint 0.3,-0.2,0.3,0.1,-0.2,0.2 \
  --speed-scale 0.6 --wait
wait "$rec"
cat "$work/record.json"
brief

say "The move drawn (jointctl plot: setpoint vs actual, following error, effort per joint)"
show "$jointctl" plot "$work/move.csv" --output "$build/demo-move.png"
echo "(the plot: $build/demo-move.png)"

say "A target outside joint 3's range is refused with the reason (exit status 1), nothing moves"
ctl move --positions 0,0,4,0,0,0 || echo "(exit status $?)"

say "Quick stop (a fault state until reset), reset, enable, and home to zero"
show ctl quick-stop
brief
show ctl reset-fault
sleep 0.3
show ctl enable
show ctl move --positions 0,0,0,0,0,0 --wait
brief

say "What the daemon told every client (jointd/events: reliable, transient local)"
ctl events | python3 -c '
import json, sys
events = [json.loads(line) for line in sys.stdin]
for e in events:
    print("  t=%7.3f s  %s" % ((e["stamp_ns"] - events[0]["stamp_ns"]) / 1e9, e["text"]))'

say "Stop the daemon (SIGTERM: drives disabled first)"
kill -TERM "$jd"; wait "$jd" || true; jd=
tail -3 "$work/jointd.log"
kill -TERM "$sim"; wait "$sim" || true; sim=

if command -v tshark >/dev/null; then
  say "The CAN trace, decoded independently by tshark (CANopen dissector): frames by kind"
  "$root/scripts/can_frames_by_kind.py" "$work/can0.pcap"
  tshark -r "$work/can0.pcap" -d "can.subdissector,canopen" 2>/dev/null | sed -n '1,6p' | sed 's/^/  /'
fi

say "The hydraulic arm: jointsim serves hydraulic2's two CiA 408 valves, jointd closes the loops"
"$build/bin/jointsim" --config "$root/config/robots/hydraulic2.yaml" 2>"$work/hsim.log" &
sim=$!
for _ in $(seq 100); do grep -q "jointsim: ready" "$work/hsim.log" && break; sleep 0.1; done
hdomain=$((domain + 1))
"$build/bin/jointd" --config hydraulic2 --dds-domain "$hdomain" 2>"$work/hjointd.log" &
jd=$!
for _ in $(seq 200); do grep -q "real-time thread" "$work/hjointd.log" && break; sleep 0.1; done
grep -E "operational|booted" "$work/hjointd.log"
hctl() { "$jointctl" "$@" --dds-domain "$hdomain"; }
show hctl enable
show hctl move --positions 0.1,-0.2 --waypoint 0.2,0.1 --speed-scale 0.6 --wait
hctl status | python3 -c '
import json, sys
s = json.loads(sys.stdin.readline())
for j in s["joints"]:
    print("  %-6s at %8.4f m, setpoint %8.4f m, spool %+.4f (per unit)" %
          (j["name"], j["position"], j["setpoint_position"], j["effort"]))'
kill -TERM "$jd"; wait "$jd" || true; jd=
kill -TERM "$sim"; wait "$sim" || true; sim=

say "Offline calculators (jointctl: JSON Lines in, JSON Lines out)"
say "PUMA 560: forward kinematics at q = 0 and at a working pose (tool pose, 4x4, metres)"
printf '%s\n' '{"q": [0, 0, 0, 0, 0, 0]}' '{"q": [0.3, -0.6, 0.9, 0.2, 0.7, -0.4]}' |
  "$jointctl" fk --robot puma560

say "PUMA 560: every inverse-kinematics branch of that pose (nearest to the seed first)"
pose=$(echo '{"q": [0.3, -0.6, 0.9, 0.2, 0.7, -0.4]}' | "$jointctl" fk --robot puma560 |
  sed -e 's/^{"pose"://' -e 's/}$//')
echo "{\"pose\": $pose, \"q_seed\": [0.3, -0.6, 0.9, 0.2, 0.7, -0.4]}" |
  "$jointctl" ik --robot puma560 | sed 's/},{/},\n  {/g'

say "YG-1 (5-DOF): a reachable pose, and one whose orientation a 5-axis arm cannot take"
pose=$(echo '{"q": [0.2, 0.1, -0.2, 0.3, 0.5]}' | "$jointctl" fk --robot yg1 |
  sed -e 's/^{"pose"://' -e 's/}$//')
echo "{\"pose\": $pose}" | "$jointctl" ik --robot yg1
echo '{"pose": [[0,0,1,0.9],[0,1,0,0.2],[-1,0,0,0.9],[0,0,0,1]]}' | "$jointctl" ik --robot yg1 || true

say "PUMA 560: torques to hold still (gravity; qd and qdd default to zero) and to accelerate, with the terms"
echo '{"q": [0, -0.5, 0.5, 0, 0, 0]}' |
  "$jointctl" dynamics --robot puma560
echo '{"q": [0, -0.5, 0.5, 0, 0, 0], "qd": [1,0,0,0,0,0], "qdd": [0,2,0,0,0,0]}' |
  "$jointctl" dynamics --robot puma560 --terms | sed 's/,"/,\n  "/g'

say "Bad input is answered line by line (exit status 1: some line failed)"
printf '%s\n' '{"q": [0, 0, 0]}' 'not json' '{"q": [0,0,0,0,0,0], "qq": 1}' |
  "$jointctl" fk --robot puma560 || echo "(exit status $?)"

say "YG-1 drive train: motor angles -> joint angles (ball screws, parallelogram, wrist differential)"
echo '{"joint": [0.1, 0.2, -0.1, 0.3, 0.0]}' | "$jointctl" transmission --robot yg1 | sed 's/,"/,\n  "/g'
say "A jerk-limited, time-optimal, synchronized move of 3 joints"
echo '{"current_position":[0,0,0],"current_velocity":[0,0,0],"current_acceleration":[0,0,0],"target_position":[1,-0.5,0.2],"target_velocity":[0,0,0],"target_acceleration":[0,0,0],"max_velocity":[1,1,1],"max_acceleration":[2,2,2],"max_jerk":[10,10,10]}' |
  "$jointctl" plan
say "jointd --check-config: the YG-1 configuration, its joint limits and what its motors deliver"
"$build/bin/jointd" --check-config --config yg1 || true
say "More: $jointctl --help, docs/, and scripts/test.sh"
