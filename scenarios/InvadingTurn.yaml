type: InvadingTurn
summary: >
  In a bend of a two-lane road, oncoming vehicles cut the corner into the ego's lane; the ego must
  keep to the right edge of its lane to let them by.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 11.1, curve_radius: 45}
background: {activity: {remove_ego_lane: true, opposite: false}}  # RemoveRoadLane; ChangeOppositeBehavior(active=False)
actors:
  - behaviour: invading_flow
    lane: road_back_0
    offset: $offset
    distance: $distance
    speed: 8.0
    count: 4
flags: {timeout_scenario: true}
