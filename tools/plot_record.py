# jointctl plot's drawing (embedded in jointctl, run by Debian's python3 with python3-matplotlib):
# a CSV -> PNG or SVG (by the output's extension), one shared time axis. Two layouts:
#   * a `jointctl record` CSV: one row per joint: setpoint vs actual position, following error,
#     effort;
#   * a panels CSV (the rig's examples, rig/examples/): an optional first line "# TITLE", a "time"
#     column in s, and columns named "PANEL|UNIT|LABEL": one panel per PANEL, stacked in the order
#     of first appearance, titled PANEL, its y axis in UNIT, a legend entry LABEL per column.
#   python3 -c SCRIPT FILE.csv OUT.png|OUT.svg [JOINT,JOINT,...]
# Exit: 0 drawn, 2 bad input (said on stderr), 3 matplotlib missing.
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    print(f"matplotlib: {e}", file=sys.stderr)
    sys.exit(3)


def fail(text):
    print(text, file=sys.stderr)
    sys.exit(2)


def main():
    path, out = sys.argv[1], sys.argv[2]
    wanted = [j for j in sys.argv[3].split(",") if j] if len(sys.argv) > 3 else []
    title = None
    try:
        with open(path, newline="", encoding="utf-8") as f:
            first = f.readline()
            if first.startswith("#"):
                title = first[1:].strip()
            else:
                f.seek(0)
            reader = csv.DictReader(f)
            rows, lines = [], []  # each row and the file line it ends on
            for r in reader:
                rows.append(r)
                lines.append(reader.line_num)
            columns = reader.fieldnames or []
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        fail(f"{path}: {getattr(e, 'strerror', None) or e}")
    if not rows:
        fail(f"{path}: no samples (a header line and no rows, or an empty file)")
    if "time" not in columns:
        fail(f"{path}: no 'time' column: not a jointctl record CSV")
    numbers = lambda c: column(path, rows, lines, c)
    if any("|" in c for c in columns):
        return plot_panels(path, out, rows, columns, title, wanted, numbers)
    joints = []
    for c in columns:
        name, _, kind = c.rpartition(".")
        if kind in ("position", "setpoint_position", "following_error", "effort") and name not in joints:
            joints.append(name)
    if wanted:
        unknown = [j for j in wanted if j not in joints]
        if unknown:
            fail(f"--joints: {', '.join(unknown)} not in {path} (joints there: {', '.join(joints)})")
        joints = wanted
    if not joints:
        fail(f"{path}: no joint columns to plot (record with position, setpoint_position, "
             "following_error or effort)")
    t = numbers("time")
    series = lambda c: numbers(c) if c in columns else None

    panels = [("position", "position (rad | m)"), ("following_error", "following error (mrad | mm)"),
              ("effort", "effort (N m | N)")]
    fig, axes = plt.subplots(len(joints), 3, sharex=True, squeeze=False,
                             figsize=(15, 2.4 * len(joints) + 1.0))
    for i, j in enumerate(joints):
        ax = axes[i][0]
        sp, q = series(f"{j}.setpoint_position"), series(f"{j}.position")
        if sp is not None:
            ax.plot(t, sp, label="setpoint", color="tab:blue", linestyle="--")
        if q is not None:
            ax.plot(t, q, label="actual", color="tab:orange")
        ax.set_title(f"{j}: setpoint vs actual")
        ax.set_ylabel(panels[0][1])
        ax.legend(loc="best", fontsize="small")
        ax = axes[i][1]
        e = series(f"{j}.following_error")
        if e is not None:
            ax.plot(t, [1e3 * v for v in e], label="setpoint - actual", color="tab:red")
            ax.legend(loc="best", fontsize="small")
        ax.set_title(f"{j}: following error")
        ax.set_ylabel(panels[1][1])
        ax = axes[i][2]
        tau = series(f"{j}.effort")
        if tau is not None:
            ax.plot(t, tau, label="effort", color="tab:green")
            ax.legend(loc="best", fontsize="small")
        ax.set_title(f"{j}: effort")
        ax.set_ylabel(panels[2][1])
        for a in axes[i]:
            a.grid(True, alpha=0.3)
    for a in axes[-1]:
        a.set_xlabel("time (s)")
    cycles = series("cycle")
    span = f", cycles {int(cycles[0])}..{int(cycles[-1])}" if cycles else ""
    fig.suptitle(title or f"{os.path.basename(path)}: {len(rows)} samples{span}")
    save(fig, out)


def save(fig, out):
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    try:
        fig.savefig(out)
    except (OSError, ValueError) as e:
        fail(f"{out}: {e}")


def column(path, rows, lines, c):
    """Column c as numbers; a row that is short, long or not a number is refused by its line."""
    values = []
    for r, line in zip(rows, lines):
        if None in r:
            fail(f"{path}:{line}: more values than the header has columns")
        v = r[c]
        if v is None:
            fail(f"{path}:{line}: no value for column '{c}' (fewer values than the header has "
                 "columns: a truncated file?)")
        try:
            values.append(float(v))
        except ValueError:
            fail(f"{path}:{line}: column '{c}': expected a number, found '{v}'")
    return values


def plot_panels(path, out, rows, columns, title, wanted, numbers):
    if wanted:
        fail(f"--joints: {path} is a panels CSV (columns PANEL|UNIT|LABEL), it has no joints")
    panels = {}  # PANEL -> (UNIT, [(LABEL, column)]), in order of first appearance
    for c in columns:
        if c == "time":
            continue
        parts = c.split("|")
        if len(parts) != 3 or not all(p.strip() for p in parts):
            fail(f"{path}: column '{c}': expected PANEL|UNIT|LABEL")
        panel, unit, label = (p.strip() for p in parts)
        if panel in panels and panels[panel][0] != unit:
            fail(f"{path}: column '{c}': panel '{panel}' is in {panels[panel][0]}, not {unit}")
        panels.setdefault(panel, (unit, []))[1].append((label, c))
    t = numbers("time")
    data = {c: numbers(c) for _, (_, cs) in panels.items() for _, c in cs}
    fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                             figsize=(10, 2.6 * len(panels) + 1.0))
    for ax, (panel, (unit, cs)) in zip((a[0] for a in axes), panels.items()):
        for label, c in cs:
            ax.plot(t, data[c], label=label, linewidth=1.2)
        ax.set_title(panel)
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    axes[-1][0].set_xlabel("time (s)")
    fig.suptitle(title or f"{os.path.basename(path)}: {len(rows)} samples")
    save(fig, out)


main()
