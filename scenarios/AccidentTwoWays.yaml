type: AccidentTwoWays
summary: >
  A police car and two crashed cars block the ego's lane on a two-lane road; the ego must pass
  through the oncoming lane between oncoming vehicles spaced by the route's frequency.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {opposite: false, leave_space_m: 20}}  # LeaveSpaceInFront; ChangeOppositeBehavior(active=False)
actors:
  - behaviour: obstacle
    distance: $distance
    direction: right
    items:
      - {kind: police, ahead: 0, lateral: 0.2}
      - {kind: car, ahead: 7, lateral: 0.3, yaw_deg: 20}
      - {kind: car, ahead: 13, lateral: 0.1, yaw_deg: -15}
  - behaviour: actor_flow
    edges: [road_back]
    lane: 0
    speed: 10.0
    gap: $frequency
    brake_for_ego: true
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_after_trigger_m: 80}
