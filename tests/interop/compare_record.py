#!/usr/bin/env python3
"""Compares what a Cyclone DDS reader received on uavsim/state and
uavsim/outcome (cyclone_state_reader.c's output) with the run's SQLite record
written by the Fast DDS monitor, field by field.

  compare_record.py SAMPLES DISTRIBUTED_DB IN_PROCESS_DB

- The record holds exactly one distributed run; its world run id
  (runs.source_run_id) is the run id of every sample and of one outcome.
- Every state sample matches its row of `states` (position, velocity,
  attitude, rates, status, way-point index; compute_us = compute_time_s * 1e6)
  and, for steps after 0, its rows of `commands` and `decisions` (flags,
  intervals; an empty interval is NULL in the record). Doubles are compared
  bit for bit. One exception, counted and printed: SQLite stores an integral
  REAL as an integer, so a -0.0 on the wire reads back from the record as
  +0.0.
- Every state row the agents published (step 0, and step k of an agent
  active at k-1) was received exactly once.
- The outcome's state hash equals the record's and the in-process run's.
Exit 0 if all holds, 1 otherwise (each failure is printed, the first 20).
"""
import sqlite3
import struct
import sys

STATUS = {0: "active", 1: "arrived", 2: "lost"}
FLAG_BITS = ("tracked", "threat", "conflict", "head_on", "used")
TAU_EMPTY, RES_EMPTY = 1 << 5, 1 << 6

failures = []
signed_zeros = 0


def fail(msg):
    failures.append(msg)
    if len(failures) <= 20:
        print(f"FAIL: {msg}")


def bits(x):
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def from_bits(h):
    return struct.unpack("<d", struct.pack("<Q", int(h, 16)))[0]


def same(where, wire, recorded):
    """wire: a double from the sample; recorded: the record's REAL (or None)."""
    global signed_zeros
    if recorded is None:
        fail(f"{where}: record has NULL, sample has {wire!r}")
        return
    recorded = float(recorded)
    if bits(wire) == bits(recorded):
        return
    if wire == 0.0 and recorded == 0.0:  # -0.0 on the wire, +0.0 in SQLite
        signed_zeros += 1
        return
    fail(f"{where}: sample {wire!r} ({bits(wire):016x}), record {recorded!r} ({bits(recorded):016x})")


def parse(path):
    states, outcomes = [], []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            w = line.split()
            if not w:
                continue
            if w[0] == "S":
                s = {
                    "agent": int(w[1]), "run": w[2], "step": int(w[3]),
                    "v": [from_bits(x) for x in w[4:16]],
                    "status": int(w[16]), "waypoint_index": int(w[17]),
                    "compute_time_s": from_bits(w[18]), "avoiding": int(w[19]),
                    "cmd": [from_bits(x) for x in w[20:25]], "obstacles": [],
                }
                nobs = int(w[25])
                rest = w[26:]
                if len(rest) != 6 * nobs:
                    fail(f"{path}:{n}: {nobs} obstacles announced, {len(rest)} fields follow")
                    continue
                for i in range(nobs):
                    o = rest[6 * i:6 * i + 6]
                    s["obstacles"].append((int(o[0]), int(o[1]), [from_bits(x) for x in o[2:]]))
                states.append(s)
            elif w[0] == "O":
                outcomes.append({"run": w[1], "steps": int(w[2]), "collisions": int(w[3]),
                                 "waypoints_reached": int(w[4]), "waypoints_total": int(w[5]),
                                 "end_reason": int(w[6]), "state_hash": w[7], "agents_lost": int(w[8]),
                                 "pairs": int(w[9]), "agents": int(w[10]), "scenario": " ".join(w[11:])})
            else:
                fail(f"{path}:{n}: unknown line kind {w[0]!r}")
    return states, outcomes


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    samples_path, db_path, ref_path = sys.argv[1:]
    states, outcomes = parse(samples_path)
    db = sqlite3.connect(f"file:{db_path}?mode=ro", uri=True)
    ref = sqlite3.connect(f"file:{ref_path}?mode=ro", uri=True)
    runs = db.execute("SELECT run_id, source_run_id, state_hash, steps, collisions, waypoints_reached, "
                      "waypoints_total, agent_count, scenario FROM runs WHERE source = 'distributed'").fetchall()
    if len(runs) != 1:
        fail(f"{db_path}: {len(runs)} distributed runs, expected 1")
        return 1
    rid, source_run, record_hash, steps, collisions, wp_reached, wp_total, agent_count, scenario = runs[0]
    ref_hash = ref.execute("SELECT state_hash FROM runs WHERE source = 'in-process'").fetchone()
    print(f"record: run {rid} (world run {source_run}), scenario {scenario}, {agent_count} agents, "
          f"{steps} steps, hash {record_hash}; in-process hash {ref_hash[0] if ref_hash else None}")
    if ref_hash is None or ref_hash[0] != record_hash:
        fail(f"distributed record hash {record_hash} != in-process hash {ref_hash}")

    # The outcome, as Cyclone decoded it (strings and sequences of structs).
    mine = [o for o in outcomes if int(o["run"], 16) == int(source_run, 16)]
    if len(mine) != 1:
        fail(f"{len(mine)} outcomes of run {source_run} received ({len(outcomes)} in all), expected 1")
    else:
        o = mine[0]
        want = {"steps": steps, "collisions": collisions, "waypoints_reached": wp_reached,
                "waypoints_total": wp_total, "agents_lost": 0, "pairs": agent_count * (agent_count - 1) // 2,
                "agents": agent_count, "scenario": scenario}
        for k, v in want.items():
            if o[k] != v:
                fail(f"outcome {k}: received {o[k]!r}, record {v!r}")
        if o["state_hash"] != record_hash:
            fail(f"outcome state_hash {o['state_hash']} != record {record_hash}")
        print(f"outcome: hash {o['state_hash']}, {o['steps']} steps, {o['agents']} agents, {o['pairs']} pairs")

    rows = {}
    for r in db.execute("SELECT step, agent, pos_x_m, pos_y_m, pos_z_m, vel_x_mps, vel_y_mps, vel_z_mps, "
                        "roll_rad, pitch_rad, yaw_rad, roll_rate_radps, pitch_rate_radps, yaw_rate_radps, "
                        "status, waypoint_index, compute_us FROM states WHERE run_id = ?", (rid,)):
        rows[(r[0], r[1])] = r
    commands = {(r[0], r[1]): r[2:] for r in db.execute(
        "SELECT step, agent, avoiding, heading_error_rad, elevation_error_rad, roll_accel_cmd_radps2, "
        "pitch_accel_cmd_radps2, yaw_accel_cmd_radps2 FROM commands WHERE run_id = ?", (rid,))}
    decisions = {}
    for r in db.execute("SELECT step, agent, obstacle, tracked, threat, conflict, head_on, used, tau_lo_s, "
                        "tau_hi_s, r_res_lo_m, r_res_hi_m FROM decisions WHERE run_id = ?", (rid,)):
        decisions.setdefault((r[0], r[1]), {})[r[2]] = r[3:]

    seen = set()
    compared_obstacles = 0
    for s in states:
        key = (s["step"], s["agent"])
        where = f"state step {s['step']} agent {s['agent']}"
        if int(s["run"], 16) != int(source_run, 16):
            fail(f"{where}: run {s['run']}, the record's run is {source_run}")
            continue
        if key in seen:
            fail(f"{where}: received twice")
            continue
        seen.add(key)
        r = rows.get(key)
        if r is None:
            fail(f"{where}: not in the record")
            continue
        names = ("pos_x_m", "pos_y_m", "pos_z_m", "vel_x_mps", "vel_y_mps", "vel_z_mps", "roll_rad", "pitch_rad",
                 "yaw_rad", "roll_rate_radps", "pitch_rate_radps", "yaw_rate_radps")
        for i, name in enumerate(names):
            same(f"{where} {name}", s["v"][i], r[2 + i])
        if STATUS.get(s["status"]) != r[14]:
            fail(f"{where}: status {s['status']} on the wire, {r[14]!r} in the record")
        if s["waypoint_index"] != r[15]:
            fail(f"{where}: waypoint_index {s['waypoint_index']}, record {r[15]}")
        if s["step"] == 0:
            if r[16] is not None or key in commands or key in decisions:
                fail(f"{where}: the record has a compute time, command or decision at step 0")
            if s["compute_time_s"] != 0.0 or s["obstacles"] or s["avoiding"]:
                fail(f"{where}: state 0 carries a compute time or a decision")
            continue
        same(f"{where} compute_us", s["compute_time_s"] * 1e6, r[16])
        c = commands.get(key)
        if c is None:
            fail(f"{where}: no commands row")
        else:
            if s["avoiding"] != c[0]:
                fail(f"{where}: avoiding {s['avoiding']}, record {c[0]}")
            for i, name in enumerate(("heading_error_rad", "elevation_error_rad", "roll_accel_cmd_radps2",
                                      "pitch_accel_cmd_radps2", "yaw_accel_cmd_radps2")):
                same(f"{where} {name}", s["cmd"][i], c[1 + i])
        d = decisions.get(key, {})
        if sorted(d) != sorted(o[0] for o in s["obstacles"]):
            fail(f"{where}: obstacles {[o[0] for o in s['obstacles']]}, record {sorted(d)}")
            continue
        for oid, flags, (tau_lo, tau_hi, res_lo, res_hi) in s["obstacles"]:
            rd = d[oid]
            ow = f"{where} obstacle {oid}"
            for bit, name in enumerate(FLAG_BITS):
                if ((flags >> bit) & 1) != rd[bit]:
                    fail(f"{ow}: {name} {(flags >> bit) & 1}, record {rd[bit]}")
            for empty, pair, recorded, name in ((flags & TAU_EMPTY, (tau_lo, tau_hi), rd[5:7], "tau"),
                                                (flags & RES_EMPTY, (res_lo, res_hi), rd[7:9], "r_res")):
                if empty:
                    if recorded != (None, None) or pair != (0.0, 0.0):
                        fail(f"{ow}: {name} empty on the wire ({pair}), record {recorded}")
                else:
                    same(f"{ow} {name}_lo", pair[0], recorded[0])
                    same(f"{ow} {name}_hi", pair[1], recorded[1])
            compared_obstacles += 1

    # Every state the agents published must have arrived: step 0 of each
    # agent, and step k of each agent active at k-1.
    expected = {k for k, r in rows.items() if k[0] == 0 or (rows.get((k[0] - 1, k[1])) or [None] * 15)[14] == "active"}
    missing = sorted(expected - seen)
    if missing:
        fail(f"{len(missing)} of {len(expected)} published states not received, first {missing[:5]}")
    if not states:
        fail("no state sample received")
    print(f"compared {len(seen)} state samples ({len(expected)} expected), {len(commands)} command rows, "
          f"{compared_obstacles} obstacle decisions; -0.0 read back as +0.0: {signed_zeros} values")
    if failures:
        print(f"{len(failures)} failures")
        return 1
    print("ok: every sample equals the record")
    return 0


if __name__ == "__main__":
    sys.exit(main())
