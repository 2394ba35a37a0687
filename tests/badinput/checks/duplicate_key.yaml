no_collision: true
no_collision: false
