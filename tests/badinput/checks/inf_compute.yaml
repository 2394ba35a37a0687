no_collision: true
max_compute_us_per_step: .inf
