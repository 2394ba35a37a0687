name: badinput
dt_s: 0.25
duration_s: 60
speed: 3
agents:
  - name: A1
    position_enu_m: [0, -100, 0]
    velocity_enu_mps: [0, 18, 0]
    waypoints_enu_m: [[0, 100, 0]]
  - name: A2
    position_enu_m: [300, -100, 0]
    velocity_enu_mps: [0, 18, 0]
    waypoints_enu_m: [[300, 100, 0]]
