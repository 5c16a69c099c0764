type: HazardAtSideLaneTwoWays
summary: >
  Two slow cyclists ride at the right edge of the ego's lane on a two-lane road; the ego overtakes
  them, using the oncoming lane when there is no room, between oncoming vehicles.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {opposite: false, leave_space_m: 20}}  # LeaveSpaceInFront; ChangeOppositeBehavior(active=False)
actors:
  - behaviour: side_riders
    distance: $distance
    speed_kmh: $bicycle_speed
    drive_distance: $bicycle_drive_distance
    count: 2
  - {behaviour: actor_flow, edges: [road_back], lane: 0, speed: 10.0, gap: $frequency, brake_for_ego: true}
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_after_trigger_m: 90}
