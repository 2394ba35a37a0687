#!/usr/bin/env python3
"""Draws the pictures of docs/RESULTS.md (called by scripts/results.sh).

  plot_results.py runs.csv OUTDIR SCENARIO=RECORD.db [SCENARIO=RECORD.db ...]

runs.csv: `uavsim montecarlo --runs-csv` (one line per run and mode); each
RECORD.db: one run recorded with `uavsim run --in-process --record`. Writes
OUTDIR/<scenario>_trajectories.png (the recorded run, seen from above, with
the collision points) and OUTDIR/<scenario>_clearance.png (a histogram of
each run's minimum clearance, one panel per mode). Needs matplotlib.
"""
import collections
import csv
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def trajectories(db, scenario, out):
    con = sqlite3.connect(db)
    run = con.execute("SELECT run_id, seed, collisions, waypoints_reached, waypoints_total FROM runs "
                      "ORDER BY run_id DESC LIMIT 1").fetchone()
    rows = con.execute("SELECT agent, pos_x_m, pos_y_m FROM states WHERE run_id = ? ORDER BY agent, step",
                       (run[0],)).fetchall()
    wps = con.execute("SELECT agent, waypoints_enu_m FROM agents WHERE run_id = ?", (run[0],)).fetchall()
    collisions = con.execute(
        "SELECT s.pos_x_m, s.pos_y_m FROM events e JOIN states s ON s.run_id = e.run_id AND s.step = e.step "
        "AND s.agent = e.agent_a WHERE e.run_id = ? AND e.type LIKE 'collision%'", (run[0],)).fetchall()
    con.close()
    paths = collections.defaultdict(lambda: ([], []))
    for a, x, y in rows:
        paths[a][0].append(x)
        paths[a][1].append(y)
    fig, ax = plt.subplots(figsize=(6.4, 6.4), dpi=100)
    cmap = plt.get_cmap("tab20")
    for i, (a, (xs, ys)) in enumerate(sorted(paths.items())):
        ax.plot(xs, ys, lw=0.8, color=cmap(i % 20))
        ax.plot(xs[0], ys[0], "o", ms=3, color=cmap(i % 20))
    for a, text in wps:
        for w in _parse_waypoints(text):
            ax.plot(w[0], w[1], "x", ms=4, color="black")
    for x, y in collisions:
        ax.plot(x, y, "*", ms=12, color="red")
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(f"{scenario}, default preset, run {run[1]}: {run[2]} collisions, "
                 f"{run[3]}/{run[4]} way-points", fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{scenario}_trajectories.png"))
    plt.close(fig)


def _parse_waypoints(text):
    text = text.strip().strip("[]")
    out = []
    for part in text.split("],"):
        nums = [float(x) for x in part.replace("[", "").replace("]", "").split(",") if x.strip()]
        if len(nums) == 3:
            out.append(nums)
    return out


def clearance(runs, scenario, out):
    by_mode = collections.OrderedDict()
    for r in runs:
        if r["scenario"] == scenario:
            by_mode.setdefault(r["mode"], []).append(float(r["min_clearance_m"]))
    if not by_mode:
        return
    n = len(by_mode)
    fig, axes = plt.subplots(n, 1, figsize=(6.4, 1.25 * n + 0.8), dpi=100, sharex=True)
    if n == 1:
        axes = [axes]
    lo = min(min(v) for v in by_mode.values())
    hi = max(max(v) for v in by_mode.values())
    bins = [lo + (hi - lo) * k / 40 for k in range(41)] if hi > lo else 10
    for ax, (mode, v) in zip(axes, by_mode.items()):
        collided = sum(1 for x in v if x <= 0.0)
        ax.hist(v, bins=bins, color="tab:blue" if collided == 0 else "tab:orange")
        ax.axvline(0.0, color="red", lw=1)
        ax.set_ylabel(mode, rotation=0, ha="right", va="center", fontsize=8)
        ax.text(0.99, 0.8, f"{collided}/{len(v)} runs <= 0 m", transform=ax.transAxes, ha="right", fontsize=8)
        ax.tick_params(labelsize=8)
    axes[-1].set_xlabel("minimum clearance of the run over all pairs (m); <= 0 is a collision")
    axes[0].set_title(f"{scenario}: minimum clearance per run, 100 runs per mode, same seeds", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{scenario}_clearance.png"))
    plt.close(fig)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    runs_csv, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    with open(runs_csv) as f:
        runs = list(csv.DictReader(f))
    for arg in sys.argv[3:]:
        scenario, db = arg.split("=", 1)
        trajectories(db, scenario, out)
        clearance(runs, scenario, out)


if __name__ == "__main__":
    main()
