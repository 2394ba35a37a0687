#!/usr/bin/env python3
"""Reproduction study of the paper's Table V (issue 15): writes docs/PAPER.md's tables.

Usage: scripts/paper_study.py [--build DIR] [--runs N] [--out FILE] [--figures DIR] [--jobs N]
       (defaults: build, 100, docs/PAPER.md, docs/figures; run from anywhere)
The tables replace the text between the markers "<!-- study:begin -->" and
"<!-- study:end -->" of the output file; the rest of it is left as it is.

Each *reading* is the `interval-paper` preset (the paper's text) with one
choice the text leaves open set one way:
  width   the velocity box of Eq. 3: Table II's range sigma 0.5 m or the
          0.1 m of the authors' OpenMAS; the interval difference [S_k] - [S_k-1]
          or the difference against the previous midpoint [S_k] - mid [S_k-1]
  trigger sup tau >= 0 (the paper's III-A) or mid tau >= 0
  perturb the Monte-Carlo perturbation of the initial position / velocity
          (the paper gives no size)
  noise   Eq. 19's process noise w_k off or on (the paper gives no size)
Nothing the paper fixes (Table II, dt, speed, radii, tolerance) is changed.
Every reading runs 100 perturbed runs of S1, S2 and S3 (seeds 1..100) with
`uavsim montecarlo --in-process --modes scenario`; the table marks the counts
that fall inside the 95 % Wilson interval of the paper's Table V count.
The figures (one per scenario, like the paper's Figs 7-14: tracks, separation,
commands) are drawn from a recorded run of the reading closest to Table V.
Plotting needs matplotlib (Debian: python3-matplotlib); the tables do not.
"""
import argparse
import itertools
import math
import os
import re
import sqlite3
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SCENARIOS = ["s1_intersection", "s2_head_on", "s3_concentric"]
# Table V: collided runs of 100, way-points attained of (2, 2, 3) x 100.
PAPER = {"s1_intersection": (12, 100, 181, 200), "s2_head_on": (4, 100, 199, 200),
         "s3_concentric": (9, 100, 298, 300)}

WIDTHS = [  # name, range sigma (m), estimator mode
    ("table-II", 0.5, "paper-difference"),
    ("openmas-0.1", 0.1, "paper-difference"),
    ("midpoint", 0.5, "midpoint-difference"),
    ("midpoint-0.1", 0.1, "midpoint-difference"),
]
TRIGGERS = ["sup", "mid"]
PERTURBS = [  # name, position sigma (m), velocity sigma (m/s), per axis
    ("none", 0.0, 0.0),
    ("1m-1mps", 1.0, 1.0),
    ("5m-2mps", 5.0, 2.0),
    ("10m-3mps", 10.0, 3.0),
]
NOISES = [  # name, position sigma (m), attitude sigma (rad), per step
    ("off", 0.0, 0.0),
    ("w-0.1m-0.005rad", 0.1, 0.005),
]


def wilson(k, n, z=1.959963984540054):
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def inside(k, n, paper_k, paper_n):
    lo, hi = wilson(paper_k, paper_n)
    return lo <= k / n <= hi


def algorithm_block(width, trigger, noise):
    if width is None:  # the baseline: no avoidance
        return "algorithm:\n  preset: off\n"
    _, range_sigma, estimator = width
    _, pos_w, att_w = noise
    return ("algorithm:\n"
            "  preset: interval-paper\n"
            "  sensor:\n"
            f"    range_sigma_m: {range_sigma}\n"
            "  estimator:\n"
            f"    mode: {estimator}\n"
            "  avoidance:\n"
            f"    trigger: {trigger}\n"
            "  process_noise:\n"
            f"    position_sigma_m: {pos_w}\n"
            f"    attitude_sigma_rad: {att_w}\n")


def scenario_text(name, width, trigger, perturb, noise):
    with open(os.path.join(ROOT, "config", "scenarios", name + ".yaml")) as f:
        text = f.read()
    block = re.compile(r"^algorithm:\n(?:[ ]{2,}.*\n)*", re.M)
    if not block.search(text):
        raise SystemExit(f"paper_study: {name}.yaml has no algorithm section")
    text = block.sub(lambda _: algorithm_block(width, trigger, noise), text, count=1)
    if re.search(r"^perturbation:", text, re.M):
        raise SystemExit(f"paper_study: {name}.yaml already sets perturbation")
    _, pos_p, vel_p = perturb
    return text + f"perturbation:\n  position_sigma_m: {pos_p}\n  velocity_sigma_mps: {vel_p}\n"


ROW = re.compile(r"^\|?\s*(\S+)\s*\|\s*scenario\s*\|\s*(\d+)\s*\|\s*(\d+)/(\d+)[^|]*\|[^|]*\|\s*(\d+)/(\d+)[^|]*\|"
                 r"\s*([-\d.]+)\s*/\s*([-\d.]+)\s*\|")


def run_reading(uavsim, tmp, key, runs, jobs, perturb_on):
    width, trigger, perturb, noise = key
    files = []
    for name in SCENARIOS:
        path = os.path.join(tmp, f"{name}.yaml")
        with open(path, "w") as f:
            f.write(scenario_text(name, width, trigger, perturb, noise))
        files.append(path)
    md = os.path.join(tmp, "table.md")
    cmd = [uavsim, "montecarlo", "--in-process", "--modes", "scenario", "--runs", str(runs), "--seed", "1",
           "--jobs", str(jobs), "--markdown", md] + ([] if perturb_on else ["--no-perturb"]) + files
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise SystemExit(f"paper_study: {' '.join(cmd)} failed (exit {done.returncode}):\n{done.stderr}")
    out = {}
    with open(md) as f:
        for line in f:
            m = ROW.match(line.strip())
            if m:
                out[m.group(1)] = dict(collided=int(m.group(3)), runs=int(m.group(4)), wp=int(m.group(5)),
                                       wp_total=int(m.group(6)), clear_min=float(m.group(7)),
                                       clear_median=float(m.group(8)))
    if sorted(out) != sorted(SCENARIOS):
        raise SystemExit(f"paper_study: could not read the table of {md}: {sorted(out)}")
    return out


def distance(res):
    """How far a reading is from Table V: the sum over the six counts of
    |ours - paper| in units of the paper's Wilson half-width."""
    total = 0.0
    for name in SCENARIOS:
        pk, pn, pw, pwn = PAPER[name]
        for k, n, ref_k, ref_n in ((res[name]["collided"], res[name]["runs"], pk, pn),
                                   (res[name]["wp"], res[name]["wp_total"], pw, pwn)):
            lo, hi = wilson(ref_k, ref_n)
            total += abs(k / n - ref_k / ref_n) / ((hi - lo) / 2)
    return total


def label(key):
    return " / ".join(part[0] if isinstance(part, tuple) else part for part in key)


def cell(k, n, ref):
    mark = " ✓" if inside(k, n, ref[0], ref[1]) else ""
    return f"{k}/{n}{mark}"


def plot(uavsim, key, tmp, fig_dir, seed):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"paper_study: no figures ({e}); install python3-matplotlib", file=sys.stderr)
        return []
    width, trigger, perturb, noise = key
    os.makedirs(fig_dir, exist_ok=True)
    written = []
    for name in SCENARIOS:
        path = os.path.join(tmp, f"fig-{name}.yaml")
        with open(path, "w") as f:
            f.write(scenario_text(name, width, trigger, perturb, noise))
        db = os.path.join(tmp, f"fig-{name}.db")
        if os.path.exists(db):
            os.remove(db)
        subprocess.run([uavsim, "run", "--in-process", path, "--seed", str(seed), "--record", db]
                       + (["--perturb"] if perturb[1] > 0 or perturb[2] > 0 else []),
                       check=True, stdout=subprocess.DEVNULL)
        con = sqlite3.connect(db)
        agents = [r[0] for r in con.execute("SELECT name FROM agents ORDER BY agent")]
        fig = plt.figure(figsize=(12, 9), dpi=100)
        ax = fig.add_subplot(2, 2, 1, projection="3d")
        for a, agent in enumerate(agents):
            rows = con.execute("SELECT pos_x_m, pos_y_m, pos_z_m FROM states WHERE agent = ? ORDER BY step",
                               (a,)).fetchall()
            ax.plot([r[0] for r in rows], [r[1] for r in rows], [r[2] for r in rows], label=agent)
        ax.set_xlabel("x east (m)")
        ax.set_ylabel("y north (m)")
        ax.set_zlabel("z up (m)")
        ax.set_title("trajectories (cf. Figs 7, 10, 13)")
        ax.legend()
        ax = fig.add_subplot(2, 2, 2)
        for a_, b_ in itertools.combinations(range(len(agents)), 2):
            rows = con.execute("SELECT time_s, clearance_m + 0.0 FROM separations WHERE agent_a = ? AND agent_b = ? "
                               "ORDER BY step", (a_, b_)).fetchall()
            ax.plot([r[0] for r in rows], [r[1] for r in rows], label=f"{agents[a_]}-{agents[b_]}")
        ax.axhline(0.0, color="red", lw=0.8, ls="--", label="contact (clearance 0)")
        ax.set_yscale("symlog", linthresh=10)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("clearance (m)")
        ax.set_title("separation (cf. Figs 8, 11, 14)")
        ax.legend()
        for i, (col, what) in enumerate((("pitch_accel_cmd_radps2", "pitch"), ("yaw_accel_cmd_radps2", "yaw"))):
            ax = fig.add_subplot(2, 2, 3 + i)
            for a, agent in enumerate(agents):
                rows = con.execute(f"SELECT step, {col} FROM commands WHERE agent = ? ORDER BY step", (a,)).fetchall()
                ax.plot([r[0] * 0.25 for r in rows], [r[1] for r in rows], label=agent)
            ax.set_xlabel("time (s)")
            ax.set_ylabel(f"{what} acceleration command (rad/s²)")
            ax.set_title(f"{what} commands (cf. Figs 9, 12)")
            ax.legend()
        con.close()
        fig.suptitle(f"{name}, seed {seed}: {label(key)}")
        fig.tight_layout()
        out = os.path.join(fig_dir, f"paper_{name}.png")
        fig.savefig(out)
        plt.close(fig)
        written.append(out)
    return written


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "PAPER.md"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs", "figures"))
    ap.add_argument("--figure-seed", type=int, default=1)
    args = ap.parse_args(argv)
    uavsim = os.path.join(args.build, "cli", "uavsim")
    if not os.access(uavsim, os.X_OK):
        print(f"paper_study: {uavsim} not found; build first (cmake --build build --target uavsim)", file=sys.stderr)
        return 2
    begin, end = "<!-- study:begin -->\n", "<!-- study:end -->"
    with open(args.out) as f:
        if not (lambda d: begin in d and end in d)(f.read()):
            print(f"paper_study: {args.out} has no '{begin.strip()}' ... '{end}' section", file=sys.stderr)
            return 2
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        keys = list(itertools.product(WIDTHS, TRIGGERS, PERTURBS, NOISES))
        for i, key in enumerate(keys):
            perturb_on = key[2][1] > 0 or key[2][2] > 0
            results[key] = run_reading(uavsim, tmp, key, args.runs, args.jobs, perturb_on)
            print(f"[{i + 1}/{len(keys)}] {label(key)}: distance {distance(results[key]):.1f}", file=sys.stderr)
        baselines = {}
        for perturb in PERTURBS:
            key = (None, "-", perturb, NOISES[0])
            baselines[perturb] = run_reading(uavsim, tmp, key, args.runs, args.jobs, perturb[1] > 0 or perturb[2] > 0)
        ranked = sorted(keys, key=lambda k: distance(results[k]))
        best = ranked[0]
        figures = plot(uavsim, best, tmp, args.figures, args.figure_seed)

    lines = []
    pr = lambda s="": lines.append(s)
    pr(f"Generated by `scripts/paper_study.py` ({args.runs} runs per scenario and reading, seeds 1..{args.runs}, "
       "in-process). ✓: inside the 95 % Wilson interval of the paper's count.")
    pr()
    pr("| paper Table V | S1 collided | S1 way-points | S2 collided | S2 way-points | S3 collided | S3 way-points |")
    pr("|---|---|---|---|---|---|---|")
    row = []
    for name in SCENARIOS:
        pk, pn, pw, pwn = PAPER[name]
        for k, n in ((pk, pn), (pw, pwn)):
            lo, hi = wilson(k, n)
            row.append(f"{k}/{n} (CI {100 * lo:.1f}–{100 * hi:.1f} %)")
    pr("| paper | " + " | ".join(row) + " |")
    pr()
    pr("| # | width / trigger / perturbation / process noise | S1 collided | S1 way-points | S2 collided | "
       "S2 way-points | S3 collided | S3 way-points | inside | distance | min clearance S1/S2/S3 (m) |")
    pr("|---|---|---|---|---|---|---|---|---|---|---|")
    for rank, key in enumerate(ranked, 1):
        res = results[key]
        cells, hits = [], 0
        for name in SCENARIOS:
            pk, pn, pw, pwn = PAPER[name]
            r = res[name]
            cells.append(cell(r["collided"], r["runs"], (pk, pn)))
            cells.append(cell(r["wp"], r["wp_total"], (pw, pwn)))
            hits += inside(r["collided"], r["runs"], pk, pn) + inside(r["wp"], r["wp_total"], pw, pwn)
        clear = " / ".join(f"{res[n]['clear_min']:.2f}" for n in SCENARIOS)
        pr(f"| {rank} | {label(key)} | " + " | ".join(cells) + f" | {hits}/6 | {distance(res):.1f} | {clear} |")
    pr()
    pr("For scale, the same runs with avoidance off (preset `off`), per perturbation:")
    pr()
    pr("| perturbation | S1 collided | S2 collided | S3 collided |")
    pr("|---|---|---|---|")
    for perturb in PERTURBS:
        b = baselines[perturb]
        pr(f"| {perturb[0]} | " + " | ".join(f"{b[n]['collided']}/{b[n]['runs']}" for n in SCENARIOS) + " |")
    pr()
    full = [k for k in ranked if sum(
        inside(results[k][n]["collided"], 100 if args.runs == 100 else results[k][n]["runs"], PAPER[n][0], PAPER[n][1])
        + inside(results[k][n]["wp"], results[k][n]["wp_total"], PAPER[n][2], PAPER[n][3]) for n in SCENARIOS) == 6]
    if full:
        pr("Readings with all six counts inside Table V's intervals: " + "; ".join(label(k) for k in full) + ".")
    else:
        pr("No reading has all six counts inside Table V's intervals; the closest (smallest distance) is "
           f"**{label(best)}**.")
    pr()
    pr("Distance: the sum over the six counts of |our rate − the paper's| in units of the half-width of the "
       "paper's Wilson interval (0 = the same numbers; each count inside its interval adds less than 1).")
    if figures:
        pr()
        pr(f"Figures of reading **{label(best)}**, seed {args.figure_seed}: " + ", ".join(
            f"`{os.path.relpath(p, os.path.dirname(args.out))}`" for p in figures) + ".")
    with open(args.out) as f:
        doc = f.read()
    head, rest = doc.split(begin, 1)
    text = head + begin + "\n".join(lines) + "\n" + end + rest.split(end, 1)[1]
    tmp_out = args.out + ".tmp"
    with open(tmp_out, "w") as f:
        f.write(text)
    os.replace(tmp_out, args.out)
    print(f"paper_study: wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
