# Reads a `jointctl record` CSV with Python's csv module (an independent reader) and prints what
# the tests assert, as one JSON object: rows, first/last cycle, whether every cycle in between is
# there once, rows while moving, the columns, the time of the first row.
import csv
import json
import sys

with open(sys.argv[1], newline="") as f:
    reader = csv.DictReader(f)
    rows = list(reader)
    columns = reader.fieldnames or []
cycles = [int(r["cycle"]) for r in rows]
print(json.dumps({
    "rows": len(rows),
    "columns": columns,
    "first_cycle": cycles[0] if cycles else None,
    "last_cycle": cycles[-1] if cycles else None,
    "consecutive": all(b == a + 1 for a, b in zip(cycles, cycles[1:])),
    "moving_rows": sum(1 for r in rows if r["motion"] == "moving"),
    "first_time": float(rows[0]["time"]) if rows else None,
    "all_numbers": all(float(r[c]) == float(r[c]) for r in rows for c in columns
                       if c not in ("state", "motion")),
}))
