#!/usr/bin/env bash
# The "frames by kind" part of scripts/demo.sh: jointd writes a CAN trace of its boot and a
# second of cycles on the in-process rig, and the very command the demo runs turns it into the
# table. It used to be an awk program only gawk runs (Debian's awk is mawk: two syntax errors,
# no table, hidden by `|| true`). Checks: exit 0, nothing on stderr, one row per kind the bus
# carries with the counts tshark saw. Exit 77 (skipped) without tshark.
set -euo pipefail
src=$1 build=$2
command -v tshark >/dev/null || { echo "SKIPPED: no tshark"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# The demo runs exactly this command on its trace, and no longer hides its failure.
grep -q '"$root/scripts/can_frames_by_kind.py" "$work/can0.pcap"$' "$src/scripts/demo.sh" ||
  fail "demo.sh does not run scripts/can_frames_by_kind.py on its trace"
grep -q 'strtonum' "$src/scripts/demo.sh" && fail "demo.sh still needs gawk (strtonum)"

"$build/bin/jointd" --no-dds --rt-priority 0 --duration 1 --can-trace "$work/can0.pcap" \
  2>"$work/jointd.log" || { cat "$work/jointd.log"; fail "jointd did not run"; }
"$src/scripts/can_frames_by_kind.py" "$work/can0.pcap" >"$work/table" 2>"$work/err" ||
  { cat "$work/err"; fail "can_frames_by_kind.py exited $?"; }
[ ! -s "$work/err" ] || { cat "$work/err"; fail "stderr not empty"; }
cat "$work/table"

# Every kind a booting, cycling PUMA bus carries, each with a count > 0.
count() { sed -n "s/^ *\([0-9][0-9]*\)  $1.*/\1/p" "$work/table"; }
for kind in "NMT" "SYNC" "TPDO1" "RPDO1" "SDO responses" "SDO requests" "heartbeats"; do
  n=$(count "$kind")
  [ -n "$n" ] && [ "$n" -gt 0 ] || fail "no row for $kind"
done
# Six drives: one RPDO1 and one TPDO1 per drive per SYNC (within the first and last cycle).
sync=$(count SYNC) rpdo=$(count RPDO1) tpdo=$(count TPDO1)
[ "$rpdo" -eq $((6 * sync)) ] || fail "RPDO1 $rpdo is not 6 x SYNC $sync"
[ "$tpdo" -ge $((6 * (sync - 1))) ] && [ "$tpdo" -le $((6 * sync)) ] ||
  fail "TPDO1 $tpdo is not about 6 x SYNC $sync"
# Rows sorted by count, most frequent first; the total is every frame tshark read.
sort -rn -c <(awk '{print $1}' "$work/table") || fail "rows not sorted by count"
total=$(awk '{s += $1} END {print s}' "$work/table")
frames=$(tshark -r "$work/can0.pcap" 2>/dev/null | wc -l)
[ "$total" -eq "$frames" ] || fail "table counts $total frames, the trace holds $frames"
# A file that is no trace: the reason, exit 1.
echo "not a pcap" >"$work/bad.pcap"
if "$src/scripts/can_frames_by_kind.py" "$work/bad.pcap" 2>"$work/err"; then fail "bad file accepted"; fi
grep -q "tshark failed on $work/bad.pcap" "$work/err" || { cat "$work/err"; fail "no reason"; }
echo "ok: frames by kind, $total frames"
