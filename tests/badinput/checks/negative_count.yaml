max_collided_runs: -1
