# Expectations of `uavsim run --in-process config/scenarios/s1_intersection.yaml
# --seed 1 --record FILE.db`, checked with `uavsim check FILE.db THIS_FILE`.
# Seed 1 gives: no collision, A1-A2 minimum clearance 49.08 m at t = 25.00 s,
# A2 at its way-point at 34.00 s and A1 at 52.75 s (it misses the way-point
# on the first pass and the turn-circle capture brings it back; all_arrived,
# 211 steps),
# under 100 us for the slowest agent step. The thresholds keep a margin below
# that; the state hash pins the run bit for bit (it changes with any change
# of the core's arithmetic: then re-run, look, and update it here).
no_collision: true
min_clearance_m:
  A1-A2: 10.0
waypoints_reached_by_s: 55
end_reason: all_arrived
state_hash: "8d33dce2997771bd"
# An agent step takes 5-70 us here. A distributed record holds the agent
# thread's CPU time (a preempted agent process's wait for a core is not
# counted), an in-process record wall time, where a few steps reach 2 ms
# when ctest runs jobs in parallel. 50 ms, a fifth of the real-time budget
# dt = 250 ms, leaves room for that and still catches a runaway step.
max_compute_us_per_step: 50000
max_collided_runs: 0
