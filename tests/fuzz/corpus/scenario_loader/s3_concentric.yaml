# S3, three-agent concentric (ALGORITHM.md §8).
# Source: paper Tables III/IV (Douthwaite, De Freitas, Mihaylova, SDF 2017)
# for the starts, 120 degrees apart on the 250 m ring beginning at
# (0, -250, 0), flying at 18 m/s toward the centre; the way-points,
# diametrically opposite on the 375 m ring (1.5 R), are OpenMAS's, the paper
# does not state them. Sensor and agent numbers are the paper's Table II (the
# struct defaults). Full double precision: 250 sin(60 deg) = 216.50635094610965,
# 375 sin(60 deg) = 324.7595264191645, 18 sin(60 deg) = 15.588457268119894.
name: s3_concentric
description: "Paper scenario S3: three UAVs converging on the centre of a 250 m ring"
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
    position_enu_m: [-216.50635094610965, 125, 0]
    velocity_enu_mps: [15.588457268119894, -9, 0]
    waypoints_enu_m: [[324.7595264191645, -187.5, 0]]
  - name: A3
    radius_m: 2.5
    speed_mps: 18
    position_enu_m: [216.50635094610965, 125, 0]
    velocity_enu_mps: [-15.588457268119894, -9, 0]
    waypoints_enu_m: [[-324.7595264191645, -187.5, 0]]
