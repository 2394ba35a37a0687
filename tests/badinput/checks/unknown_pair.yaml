min_clearance_m:
  default: 2
  A1-A9: 3
