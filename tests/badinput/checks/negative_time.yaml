waypoints_reached_by_s: -5
