type: ControlLoss
summary: >
  On a two-lane road the ego drives over three patches of debris; on each its steering and
  throttle are shaken, each time to one side, and it must stay in its lane.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {}}
actors:
  # control_loss.py: debris at 14, 48 and 74 m; noise while within 2 m of each (AddNoiseToRouteEgo)
  - {behaviour: control_loss, at: [14, 48, 74], within_m: 2}
