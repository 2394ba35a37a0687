# A checks file with a misspelt key: `uavsim check` must exit 2 naming it.
no_collision: true
no_colision: true
