# config/checks/s1_intersection.yaml with a wrong state hash: `uavsim check` must
# exit 1 and print FAIL state_hash (ctest record_check_wrong_hash_fails).
no_collision: true
min_clearance_m:
  A1-A2: 10.0
waypoints_reached_by_s: 36
end_reason: all_arrived
state_hash: "0123456789abcdef"
# An agent step takes 5-70 us here, but a few reach 2 ms when ctest runs
# jobs in parallel (the process is preempted). 50 ms, a fifth of the
# real-time budget dt = 250 ms, leaves wide room for that and still catches a
# runaway step.
max_compute_us_per_step: 50000
max_collided_runs: 0
