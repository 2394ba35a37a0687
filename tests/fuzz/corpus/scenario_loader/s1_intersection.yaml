# S1, flight-path intersection (ALGORITHM.md §8).
# Source: paper Tables III/IV (Douthwaite, De Freitas, Mihaylova, SDF 2017):
# A1 starts at (0, -250, 0) flying north, A2 at 250 m from the origin on the
# south-west diagonal flying north-east; the paths cross at the origin. Their
# way-points lie on the same 250 m ring opposite their starts. Sensor and
# agent numbers are the paper's Table II (the struct defaults). The exact
# coordinates are 250 cos(pi/4) and 18 cos(pi/4) at full double precision.
name: s1_intersection
description: "Paper scenario S1: two UAVs whose flight paths cross at the origin at 45 degrees"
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
    waypoints_enu_m: [[0, 250, 0]]
  - name: A2
    radius_m: 2.5
    speed_mps: 18
    position_enu_m: [-176.7766952966369, -176.7766952966369, 0]
    velocity_enu_mps: [12.727922061357855, 12.727922061357855, 0]
    waypoints_enu_m: [[176.7766952966369, 176.7766952966369, 0]]
