#!/usr/bin/env python3
"""Frames by kind in a CAN trace (pcap, LINKTYPE_CAN_SOCKETCAN), as tshark's CANopen dissector
decodes them — a decoder nobody here wrote. Used by scripts/demo.sh; tested by
tests/scripts/can_frames_by_kind_test.sh.

usage: scripts/can_frames_by_kind.py TRACE.pcap
Prints one line per CANopen function code, most frequent first ("  1536  RPDO1 (...)").
Exit status 1 (with the reason on stderr) if tshark is missing, fails or finds no frame."""
import collections
import shutil
import subprocess
import sys

# CiA 301 function codes (the COB-ID's top 4 bits) and who sends them on jointd's bus.
KINDS = {
    0: "NMT",
    1: "SYNC (EMCY shares the code)",
    3: "TPDO1 (drives: statusword, position, torque)",
    4: "RPDO1 (jointd: controlword, target position)",
    5: "TPDO2",
    6: "RPDO2",
    11: "SDO responses",
    12: "SDO requests",
    14: "heartbeats / boot-up",
}


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    if shutil.which("tshark") is None:
        sys.stderr.write("can_frames_by_kind: tshark is not installed (Debian package tshark)\n")
        return 1
    run = subprocess.run(
        ["tshark", "-r", argv[1], "-d", "can.subdissector,canopen", "-T", "fields",
         "-e", "canopen.function_code"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        sys.stderr.write("can_frames_by_kind: tshark failed on %s: %s\n" % (argv[1], run.stderr.strip()))
        return 1
    counts = collections.Counter(int(v, 0) for v in run.stdout.split())
    if not counts:
        sys.stderr.write("can_frames_by_kind: no CANopen frame in %s\n" % argv[1])
        return 1
    for code, n in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
        print("  %8d  %s" % (n, KINDS.get(code, "function code %d" % code)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
