type: ConstructionObstacleTwoWays
summary: >
  A warning sign and construction cones close the ego's lane; the ego changes to the
  oncoming lane, between oncoming vehicles spaced by the route's frequency.
road: {template: road, front_margin: 160, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {opposite: false, leave_space_m: 20}}  # LeaveSpaceInFront; ChangeOppositeBehavior(active=False)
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
  - {behaviour: actor_flow, edges: [road_back], lane: 0, speed: 10.0, gap: $frequency, brake_for_ego: true}
flags: {timeout_scenario: true, opposite_lane_allowed: true, end_after_trigger_m: 80}
