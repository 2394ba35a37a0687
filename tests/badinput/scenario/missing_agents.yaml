name: badinput
dt_s: 0.25
duration_s: 60
