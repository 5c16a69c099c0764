type: ConstructionObstacleTwoWays
summary: >
  A warning sign and construction cones close the ego's lane; the ego changes to the
  oncoming lane, between oncoming vehicles spaced by the route's frequency.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront; the opposite flow ends the opposite traffic
actors:
  - behaviour: obstacle
    distance: $distance
    direction: right
    items:
      - {kind: sign, ahead: 0, lateral: 0.0}
      - {kind: cone, ahead: 3, lateral: 0.9}
      - {kind: cone, ahead: 3, lateral: -0.9}
      - {kind: cone, ahead: 6, lateral: 0.9}
      - {kind: cone, ahead: 6, lateral: 0.0}
      - {kind: cone, ahead: 6, lateral: -0.9}
      - {kind: cone, ahead: 10, lateral: 0.9}
      - {kind: cone, ahead: 10, lateral: -0.9}
  # OppositeActorFlow once the ego is within 50 m of the obstacle, plus Idle(5)
  - {behaviour: opposite_flow, edges: [road_back], at: $distance, start: {within_m: 50, idle_s: 5}, gap: $frequency}
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_past_actors_m: 50}  # upstream's end_wp: 50 m past the obstacle
