type: VehicleOpensDoorTwoWays
summary: >
  A car parked beside the ego's lane opens its door into the lane as the ego comes
  near; the ego must pass through the oncoming lane, between oncoming vehicles.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route,
       parking_lane: true}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront; the opposite flow ends the opposite traffic
actors:
  - behaviour: obstacle
    distance: $distance
    direction: right
    door_opens: {tta_s: 3.0, within_m: 10}  # InTimeToArrivalToLocation(3 s) or 10 m
    items: [{kind: car, ahead: 0, lateral: 2.8, door: true}]  # parked at the lane's edge: only its door enters ours
  # OppositeActorFlow 5 s after the door opens (the same trigger, then Idle(5))
  - {behaviour: opposite_flow, edges: [road_back], at: $distance, start: {tta_s: 3.0, within_m: 10, idle_s: 5}, gap: $frequency}
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_past_actors_m: 50}  # upstream's end_wp: 50 m past the obstacle
