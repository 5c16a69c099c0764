type: AccidentTwoWays
summary: >
  A police car and two crashed cars block the ego's lane on a two-lane road; the ego must pass
  through the oncoming lane between oncoming vehicles spaced by the route's frequency.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront; the opposite flow ends the opposite traffic
actors:
  - behaviour: obstacle
    distance: $distance
    direction: right
    items:
      - {kind: police, ahead: 0, lateral: 0.2}
      - {kind: car, ahead: 7, lateral: 0.3, yaw_deg: 20}
      - {kind: car, ahead: 13, lateral: 0.1, yaw_deg: -15}
  # OppositeActorFlow once the ego is within 50 m of the obstacle, plus Idle(5)
  - {behaviour: opposite_flow, edges: [road_back], at: $distance, start: {within_m: 50, idle_s: 5}, gap: $frequency}
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_past_actors_m: 50}  # upstream's end_wp: 50 m past the obstacle
