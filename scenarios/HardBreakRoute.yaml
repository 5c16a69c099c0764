type: HardBreakRoute
summary: >
  Traffic surrounds the ego; at the trigger every vehicle ahead of it brakes hard, stands still
  for 10 s and drives on.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background:
  activity:
    stop_front: {hold_s: 10, decel: 6.0}  # upstream's StopFrontVehicles, Idle(10), StartFrontVehicles
