type: ControlLoss
summary: >
  On a two-lane road the ego loses control for a few seconds: noise shakes its steering and
  throttle, and it must stay in its lane.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {}}
actors:
  - {behaviour: control_loss, duration: 6.0, steer: 0.05, accel: 0.8, period: 0.5}
