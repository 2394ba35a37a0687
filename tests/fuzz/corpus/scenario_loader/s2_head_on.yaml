# S2, head-on (ALGORITHM.md §8).
# Source: paper Tables III/IV (Douthwaite, De Freitas, Mihaylova, SDF 2017)
# for the start states on the 250 m ring; the way-points on the 375 m ring
# (1.5 R) are OpenMAS's, the paper does not state them. Sensor and agent
# numbers are the paper's Table II (the struct defaults).
name: s2_head_on
description: "Paper scenario S2: two UAVs flying head-on along the north-south axis"
dt_s: 0.25
duration_s: 120
waypoint_tolerance_m: 2
seed: 1
algorithm:
  preset: interval
agents:
  - name: A1
    radius_m: 2.5
    speed_mps: 18
    position_enu_m: [0, -250, 0]
    velocity_enu_mps: [0, 18, 0]
    waypoints_enu_m: [[0, 375, 0]]
  - name: A2
    radius_m: 2.5
    speed_mps: 18
    position_enu_m: [0, 250, 0]
    velocity_enu_mps: [0, -18, 0]
    waypoints_enu_m: [[0, -375, 0]]
