min_clearance_m:
  A1A2: 3
