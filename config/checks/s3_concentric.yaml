# Expectations of `uavsim run --in-process config/scenarios/s3_concentric.yaml
# --seed 1 --record FILE.db`, checked with `uavsim check FILE.db THIS_FILE`.
# Seed 1 gives: no collision, minimum clearances A1-A2 17.56 m, A1-A3
# 20.73 m, A2-A3 21.04 m (all near t = 14 s; 15.07, 22.33 and 18.15 m before
# issue 12's sixth round; 22.13, 20.93 and 20.01 m with
# the cones from the circumscribed spheres, before issue 12's fifth round), every agent at its way-point by
# 34.75 s (all_arrived, 139 steps), well under 100 us for the slowest agent
# step. The thresholds keep a margin below that; the state hash pins the run
# bit for bit (it changes with any change of the core's arithmetic: then
# re-run, look, and update it here).
no_collision: true
min_clearance_m:
  default: 12.0
waypoints_reached_by_s: 36
end_reason: all_arrived
state_hash: "0bd26ebfbad2fd62"
# (48b80b7ec2f4a725 before issue 12's sixth round: the estimator's bound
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
