#!/usr/bin/env python3
"""Plots the lockstep scaling curve (steps/s against agent processes, log-log)
from tables printed by bench/dds_lockstep.sh.

Usage: scripts/plot_scaling.py OUT.png LABEL=TABLE.txt [LABEL=TABLE.txt ...]
Each TABLE.txt is the benchmark's output (header line starting with N, then
one row per N). The in-process rate of the first table is drawn as a dashed
reference line. Rows whose rate is 0 (a run that failed or timed out) are
drawn as a marker at the bottom of the axis, labelled "failed".
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts or not parts[0].isdigit():
                continue
            rows.append({"n": int(parts[0]), "dds": float(parts[2]), "inproc": float(parts[3])})
    if not rows:
        sys.exit(f"{path}: no benchmark rows (expected the output of bench/dds_lockstep.sh)")
    return rows


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    floor = 0.3
    for i, arg in enumerate(sys.argv[2:]):
        label, path = arg.split("=", 1)
        rows = read_table(path)
        ok = [r for r in rows if r["dds"] > 0]
        bad = [r for r in rows if r["dds"] <= 0]
        line, = ax.plot([r["n"] for r in ok], [r["dds"] for r in ok], "o-", label=label)
        if bad:
            ax.plot([r["n"] for r in bad], [floor] * len(bad), "x", color=line.get_color(), markersize=10,
                    label=f"{label}: failed / timed out")
        if i == 0:
            ax.plot([r["n"] for r in rows], [r["inproc"] for r in rows], "k--", alpha=0.5,
                    label="in-process (same run)")
    for n, target in ((8, 1500), (32, 200), (64, 50)):
        ax.plot([n], [target], "r_", markersize=18, mew=2)
    ax.plot([], [], "r_", markersize=12, mew=2, label="targets (8: 1500, 32: 200, 64: 50)")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("agent processes N")
    ax.set_ylabel("lockstep steps/s (median)")
    ax.set_title("uavsim distributed lockstep, 2 cores, monitor on")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
