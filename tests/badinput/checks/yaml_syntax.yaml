no_collision: true
min_clearance_m: {A1-A2: 3
