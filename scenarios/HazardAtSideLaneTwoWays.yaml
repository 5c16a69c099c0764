type: HazardAtSideLaneTwoWays
summary: >
  Two slow cyclists ride at the right edge of the ego's lane on a two-lane road; the ego overtakes
  them, using the oncoming lane when there is no room, between oncoming vehicles.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
# LeaveSpaceInFront; within 50 m of the first cyclist plus 5 s, ChangeOppositeBehavior(spawn_dist=frequency):
# the oncoming traffic is the background activity's, spaced by the route's frequency
background: {activity: {leave_space_m: 20, opposite_near: {within_m: 50, idle_s: 5, spawn_dist: $frequency}}}
actors:
  - behaviour: side_riders
    distance: $distance
    speed_kmh: $bicycle_speed
    drive_distance: $bicycle_drive_distance
    count: 2
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_after_trigger_m: 90}
