#!/usr/bin/env python3
"""Plots a uavsim run record (record/SCHEMA.md) as PNG figures and an index.html.

Usage: uavsim_report.py RECORD -o DIR [--run ID]      (normally via `uavsim report`)
       uavsim_report.py --check-deps                  (exit 0 if matplotlib and numpy import)

For one run (--run ID, default the last run of the record):
  trajectories_top.png  x-y tracks, starts, way-points, collisions
  trajectories_3d.png   the same in 3-D
  clearance.png         clearance of every pair against time, with the collision line (clearance 0)
  commands.png          pitch and yaw acceleration commands against time, per agent
For a record with more than one run:
  montecarlo.png        histogram of each run's minimum clearance, per scenario
and index.html showing all of them with the outcome tables.
Every PNG is 1000 x 800 pixels. Exit: 0 written, 1 failure, 2 bad input, 3 missing modules.
"""
import argparse
import html
import json
import os
import sqlite3
import sys

EXIT_BAD_INPUT = 2
EXIT_MISSING_MODULES = 3
FIG_SIZE_IN = (10, 8)  # at DPI: 1000 x 800 pixels
DPI = 100


def import_plotting():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
        from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3-D projection)
    except ImportError as e:
        return None, None, str(e)
    return plt, np, None


class BadInput(Exception):
    pass


def open_record(path):
    if not os.path.isfile(path):
        raise BadInput(f"{path}: no such run record")
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        rows = dict(db.execute("SELECT key, value FROM meta").fetchall())
    except sqlite3.DatabaseError as e:
        raise BadInput(f"{path}: not a uavsim run record ({e})")
    if rows.get("application") != "uavsim-record":
        raise BadInput(f"{path}: not a uavsim run record (meta.application is not uavsim-record)")
    db.row_factory = sqlite3.Row
    return db


def load_run(db, run_id):
    run = db.execute("SELECT * FROM runs WHERE run_id = ?", (run_id,)).fetchone()
    agents = db.execute("SELECT * FROM agents WHERE run_id = ? ORDER BY agent", (run_id,)).fetchall()
    return run, agents


def save(fig, out_dir, name):
    fig.savefig(os.path.join(out_dir, name), dpi=DPI)


def agent_tracks(db, np, run_id):
    rows = db.execute("SELECT agent, time_s, pos_x_m, pos_y_m, pos_z_m FROM states WHERE run_id = ? "
                      "ORDER BY agent, step", (run_id,)).fetchall()
    tracks = {}
    for r in rows:
        tracks.setdefault(r["agent"], []).append((r["time_s"], r["pos_x_m"], r["pos_y_m"], r["pos_z_m"]))
    return {a: np.array(v) for a, v in tracks.items()}


def collision_points(db, run_id):
    # The position of agent_a at the start of the segment where the contact began.
    return db.execute("SELECT e.time_s, s.pos_x_m, s.pos_y_m, s.pos_z_m FROM events e JOIN states s "
                      "ON s.run_id = e.run_id AND s.step = e.step AND s.agent = e.agent_a "
                      "WHERE e.run_id = ? AND e.type = 'collision'", (run_id,)).fetchall()


def plot_trajectories(plt, np, db, run, agents, out_dir):
    tracks = agent_tracks(db, np, run["run_id"])
    hits = collision_points(db, run["run_id"])
    title = f"run {run['run_id']}: {run['scenario']}, seed {run['seed']}"

    fig, ax = plt.subplots(figsize=FIG_SIZE_IN)
    for a in agents:
        t = tracks.get(a["agent"])
        if t is None or len(t) == 0:
            continue
        line, = ax.plot(t[:, 1], t[:, 2], label=a["name"])
        ax.plot(t[0, 1], t[0, 2], "o", color=line.get_color())
        wps = json.loads(a["waypoints_enu_m"])
        if wps:
            ax.plot([w[0] for w in wps], [w[1] for w in wps], "x", color=line.get_color(), markersize=10)
    for h in hits:
        ax.plot(h["pos_x_m"], h["pos_y_m"], "r*", markersize=16)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east x [m]")
    ax.set_ylabel("north y [m]")
    ax.set_title(title + " - top view (o start, x way-point, red * collision)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    save(fig, out_dir, "trajectories_top.png")
    plt.close(fig)

    fig = plt.figure(figsize=FIG_SIZE_IN)
    ax = fig.add_subplot(projection="3d")
    z_all = []
    for a in agents:
        t = tracks.get(a["agent"])
        if t is None or len(t) == 0:
            continue
        line, = ax.plot(t[:, 1], t[:, 2], t[:, 3], label=a["name"])
        ax.scatter([t[0, 1]], [t[0, 2]], [t[0, 3]], color=line.get_color())
        z_all.extend(t[:, 3])
    for h in hits:
        ax.scatter([h["pos_x_m"]], [h["pos_y_m"]], [h["pos_z_m"]], color="red", marker="*", s=120)
    if z_all:
        lo, hi = min(z_all), max(z_all)
        pad = max(10.0, 0.1 * (hi - lo))
        ax.set_zlim(lo - pad, hi + pad)
    ax.set_xlabel("east x [m]")
    ax.set_ylabel("north y [m]")
    ax.set_zlabel("up z [m]")
    ax.set_title(title + " - 3-D")
    ax.legend(loc="upper left")
    save(fig, out_dir, "trajectories_3d.png")
    plt.close(fig)


def plot_clearance(plt, np, db, run, agents, out_dir):
    names = {a["agent"]: a["name"] for a in agents}
    rows = db.execute("SELECT agent_a, agent_b, time_s, clearance_m FROM separations WHERE run_id = ? "
                      "ORDER BY agent_a, agent_b, step", (run["run_id"],)).fetchall()
    series = {}
    for r in rows:
        series.setdefault((r["agent_a"], r["agent_b"]), []).append((r["time_s"], r["clearance_m"]))
    minima = {(p["agent_a"], p["agent_b"]): p for p in
              db.execute("SELECT * FROM pairs WHERE run_id = ?", (run["run_id"],)).fetchall()}
    fig, (full, zoom) = plt.subplots(2, 1, figsize=FIG_SIZE_IN, sharex=True)
    lowest = 0.0
    for (a, b), v in series.items():
        v = np.array(v)
        label = f"{names.get(a, a)}-{names.get(b, b)}"
        for ax in (full, zoom):
            line, = ax.plot(v[:, 0], v[:, 1], label=label)
        m = minima.get((a, b))
        if m is not None:
            zoom.plot(m["time_s"], m["min_clearance_m"], "v", color=line.get_color(), markersize=9)
            lowest = max(lowest, m["min_clearance_m"])
    for ax in (full, zoom):
        ax.axhline(0.0, color="red", linestyle="--", label="collision (clearance 0)")
        ax.grid(True, alpha=0.3)
        ax.set_ylabel("clearance [m]")
    zoom.set_ylim(-5.0, max(50.0, 3.0 * lowest))
    full.set_title(f"run {run['run_id']}: {run['scenario']}, seed {run['seed']} - clearance "
                   "(centre distance - both radii) per pair")
    zoom.set_title("close up (v: minimum on the segments)")
    zoom.set_xlabel("time [s]")
    full.legend(loc="best")
    fig.tight_layout()
    save(fig, out_dir, "clearance.png")
    plt.close(fig)


def plot_commands(plt, np, db, run, agents, out_dir):
    rows = db.execute("SELECT agent, step, avoiding, pitch_accel_cmd_radps2, yaw_accel_cmd_radps2 FROM commands "
                      "WHERE run_id = ? ORDER BY agent, step", (run["run_id"],)).fetchall()
    if not rows:
        return False
    dt = run["dt_s"]
    per_agent = {}
    for r in rows:  # a command of row `step` was decided at step - 1
        per_agent.setdefault(r["agent"], []).append(((r["step"] - 1) * dt, r["pitch_accel_cmd_radps2"],
                                                     r["yaw_accel_cmd_radps2"], r["avoiding"]))
    fig, axes = plt.subplots(len(agents), 1, figsize=FIG_SIZE_IN, sharex=True, squeeze=False)
    for ax, a in zip(axes[:, 0], agents):
        v = np.array(per_agent.get(a["agent"], [(0.0, 0.0, 0.0, 0)]))
        ax.step(v[:, 0], v[:, 1], where="post", label="pitch accel cmd")
        ax.step(v[:, 0], v[:, 2], where="post", label="yaw accel cmd")
        ax.fill_between(v[:, 0], 0, 1, where=v[:, 3] > 0, step="post", color="orange", alpha=0.2,
                        transform=ax.get_xaxis_transform(), label="avoiding")
        lim = max(0.05, 1.2 * float(np.max(np.abs(v[:, 1:3]))))
        ax.set_ylim(-lim, lim)
        ax.set_ylabel(f"{a['name']} [rad/s^2]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
    axes[0, 0].set_title(f"run {run['run_id']}: {run['scenario']}, seed {run['seed']} - commands")
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    save(fig, out_dir, "commands.png")
    plt.close(fig)
    return True


def run_minima(db):
    rows = db.execute("SELECT r.run_id, r.scenario, r.seed, r.status, r.end_reason, r.collisions, "
                      "r.waypoints_reached, r.waypoints_total, r.duration_s, r.state_hash, "
                      "min(p.min_clearance_m) AS min_clearance_m FROM runs r LEFT JOIN pairs p "
                      "ON p.run_id = r.run_id GROUP BY r.run_id ORDER BY r.run_id").fetchall()
    return rows


def plot_montecarlo(plt, np, runs, out_dir):
    by_scenario = {}
    for r in runs:
        if r["min_clearance_m"] is not None:
            by_scenario.setdefault(r["scenario"], []).append(r["min_clearance_m"])
    fig, ax = plt.subplots(figsize=FIG_SIZE_IN)
    values = [v for vs in by_scenario.values() for v in vs]
    if values:
        bins = np.histogram_bin_edges(np.array(values), bins=min(40, max(5, len(values) // 2)))
        ax.hist(list(by_scenario.values()), bins=bins, stacked=True, label=list(by_scenario.keys()))
    ax.axvline(0.0, color="red", linestyle="--", label="collision (clearance 0)")
    ax.set_xlabel("minimum clearance of the run over all pairs [m]")
    ax.set_ylabel("runs")
    ax.yaxis.get_major_locator().set_params(integer=True)
    collided = sum(1 for r in runs if (r["collisions"] or 0) > 0)
    ax.set_title(f"Monte Carlo: {len(runs)} runs, {collided} with a collision")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    save(fig, out_dir, "montecarlo.png")
    plt.close(fig)


def table(headers, rows):
    out = ["<table><tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in headers) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{html.escape('' if c is None else str(c))}</td>" for c in r) + "</tr>")
    return "\n".join(out + ["</table>"])


def num(v, fmt="{:.2f}"):
    return "" if v is None else fmt.format(v)


def write_index(db, run, agents, runs, images, out_dir):
    rid = run["run_id"]
    pairs = db.execute("SELECT * FROM pairs WHERE run_id = ? ORDER BY agent_a, agent_b", (rid,)).fetchall()
    gaps = db.execute("SELECT * FROM gaps WHERE run_id = ? ORDER BY from_step", (rid,)).fetchall()
    names = {a["agent"]: a["name"] for a in agents}
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>uavsim report: run {rid} ({html.escape(run['scenario'])})</title>",
        "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
        "td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}img{max-width:100%}</style></head><body>",
        f"<h1>uavsim report: run {rid}, {html.escape(run['scenario'])}, seed {run['seed']}</h1>",
        table(["status", "end reason", "steps", "duration [s]", "collisions", "way-points", "state hash",
               "source", "version", "started", "ended"],
              [[run["status"], run["end_reason"], run["steps"], num(run["duration_s"]), run["collisions"],
                f"{run['waypoints_reached'] if run['waypoints_reached'] is not None else '-'}/{run['waypoints_total']}",
                run["state_hash"], run["source"], f"{run['software_version']} ({run['git_revision']})",
                run["started_at"], run["ended_at"]]]),
        "<h2>Pairs</h2>",
        table(["pair", "min clearance [m]", "min centre distance [m]", "at [s]", "collisions"],
              [[f"{names.get(p['agent_a'])}-{names.get(p['agent_b'])}", num(p["min_clearance_m"]),
                num(p["min_distance_m"]), num(p["time_s"]), p["collisions"]] for p in pairs]),
        "<h2>Agents</h2>",
        table(["agent", "way-points", "reached at [s]", "final status"],
              [[a["name"], f"{a['waypoints_reached']}/{a['waypoints_total']}",
                ", ".join(num(t) for t in json.loads(a["waypoint_times_s"])), a["final_status"]] for a in agents]),
    ]
    if gaps:
        parts += ["<h2>Gaps in the record</h2>",
                  table(["from step", "to step", "reason"], [[g["from_step"], g["to_step"], g["reason"]] for g in gaps])]
    for title, name in images:
        parts.append(f"<h2>{html.escape(title)}</h2><img src='{name}' alt='{html.escape(title)}'>")
    if "commands.png" not in [n for _, n in images]:
        parts.append("<p>No commands in this record (decisions were not recorded).</p>")
    if len(runs) > 1:
        parts += ["<h2>Monte Carlo: every run of the record</h2>", "<img src='montecarlo.png' alt='Monte Carlo'>",
                  table(["run", "scenario", "seed", "status", "end reason", "collisions", "way-points",
                         "min clearance [m]", "duration [s]", "state hash"],
                        [[r["run_id"], r["scenario"], r["seed"], r["status"], r["end_reason"], r["collisions"],
                          f"{r['waypoints_reached'] if r['waypoints_reached'] is not None else '-'}/{r['waypoints_total']}",
                          num(r["min_clearance_m"]), num(r["duration_s"]), r["state_hash"]] for r in runs])]
    parts.append("</body></html>\n")
    with open(os.path.join(out_dir, "index.html"), "w", encoding="utf-8") as f:
        f.write("\n".join(parts))


def main(argv):
    parser = argparse.ArgumentParser(prog="uavsim report", description=__doc__.splitlines()[0])
    parser.add_argument("record", nargs="?")
    parser.add_argument("-o", "--output")
    parser.add_argument("--run", type=int)
    parser.add_argument("--check-deps", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    plt, np, missing = import_plotting()
    if missing:
        print(f"uavsim report: {sys.executable} cannot import the plotting modules: {missing} "
              "(apt-get install python3-matplotlib python3-numpy)", file=sys.stderr)
        return EXIT_MISSING_MODULES
    if args.check_deps:
        return 0
    if not args.record or not args.output:
        parser.print_usage(sys.stderr)
        return EXIT_BAD_INPUT
    try:
        db = open_record(args.record)
        runs = run_minima(db)
        if not runs:
            raise BadInput(f"{args.record}: the record holds no runs")
        run_id = args.run if args.run is not None else runs[-1]["run_id"]
        run, agents = load_run(db, run_id)
        if run is None:
            raise BadInput(f"{args.record}: no run {run_id} in the record")
    except BadInput as e:
        print(f"uavsim report: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    os.makedirs(args.output, exist_ok=True)
    plot_trajectories(plt, np, db, run, agents, args.output)
    plot_clearance(plt, np, db, run, agents, args.output)
    images = [("Trajectories, top view", "trajectories_top.png"), ("Trajectories, 3-D", "trajectories_3d.png"),
              ("Clearance against time", "clearance.png")]
    if plot_commands(plt, np, db, run, agents, args.output):
        images.append(("Pitch and yaw commands", "commands.png"))
    if len(runs) > 1:
        plot_montecarlo(plt, np, runs, args.output)
    write_index(db, run, agents, runs, images, args.output)
    written = [n for _, n in images] + (["montecarlo.png"] if len(runs) > 1 else []) + ["index.html"]
    print(f"report of run {run_id} ({len(runs)} run(s) in the record) written to {args.output}/: {', '.join(written)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
