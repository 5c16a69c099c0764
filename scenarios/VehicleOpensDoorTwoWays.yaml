type: VehicleOpensDoorTwoWays
summary: >
  A car parked beside the ego's lane opens its door into the lane as the ego comes
  near; the ego must pass through the oncoming lane, between oncoming vehicles.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route,
       parking_lane: true}
background: {activity: {opposite: false, leave_space_m: 20}}  # LeaveSpaceInFront; ChangeOppositeBehavior(active=False)
actors:
  - behaviour: obstacle
    distance: $distance
    direction: right
    door_gap: 25
    items: [{kind: car, ahead: 0, lateral: 2.8, door: true}]  # parked at the lane's edge: only its door enters ours
  - {behaviour: actor_flow, edges: [road_back], lane: 0, speed: 10.0, gap: $frequency, brake_for_ego: true}
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_after_trigger_m: 70}
