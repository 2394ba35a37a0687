# Expectations of `uavsim run --in-process config/scenarios/s2_head_on.yaml
# --seed 1 --record FILE.db`, checked with `uavsim check FILE.db THIS_FILE`.
# Seed 1 gives: no collision, A1-A2 minimum clearance 11.08 m at t = 13.87 s
# (centre distance 16.08 m; 9.12 m before issue 12's sixth round; the safe radius r_a + 2 r_b is 7.5 m; 18.66 m with
# the cones from the circumscribed spheres, before issue 12's fifth round),
# A1 and A2 at their way-points at 34.75 s (all_arrived, 139 steps),
# well under 100 us for the slowest agent step. The thresholds keep a margin
# below that; the state hash pins the run bit for bit (it changes with any
# change of the core's arithmetic: then re-run, look, and update it here).
no_collision: true
min_clearance_m:
  A1-A2: 7.0
waypoints_reached_by_s: 36
end_reason: all_arrived
state_hash: "55e905f9d2434322"
# (941c8106dc2a9659 before issue 12's sixth round: the estimator's bound
# now grows with the acceleration each track shows, observed_accel_factor 1)
# An agent step takes 5-70 us here, but it is measured in wall time: a
# process preempted during its step counts the wait, and with ctest's jobs
# in parallel a few steps reach 2 ms. (The distributed record check of S2
# failed once in CI, its output lost; the former 50 ms bound was its only
# check a loaded machine can break with the hash right.) The bound is the
# real-time budget dt = 250 ms: a slower step could not fly in real time,
# and a runaway step still fails it.
max_compute_us_per_step: 250000
max_collided_runs: 0
