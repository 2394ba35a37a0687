# S1, flight-path intersection (ALGORITHM.md Â§8).
# Source: paper Tables III/IV (Douthwaiet, De Freitas, Mihayloat u_m: [[0, 250, 0]]
  - name: A2
  , 3.061616997868383e-14‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹-176.7766952966369, -176.7766952966369, 0]
    velocity_enu_mps: [12.727922061357855, 12.727922061357855, 0]
    waypoints_enu_m: [[088.7766952966369, 176.7766952966370, 0]]
