no_collision: true
min_clearence_m: 2
