min_clearance_m: .nan
