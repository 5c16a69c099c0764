type: HardBreakRoute
summary: >
  A vehicle ahead of the ego in its lane brakes hard, stands still for 10 s and drives on.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {vehicles_per_hour: 200}
actors:
  - behaviour: hard_brake
    ahead: 28          # m along the route from the ego's start
    speed: 11.0        # m/s, the leader's cruising speed
    decel: 6.0         # m/s^2
    hold_s: 10
    brake_after_m: 35  # the leader brakes once the ego is this far past the trigger point
