no_collision: yes please
