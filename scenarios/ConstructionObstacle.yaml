type: ConstructionObstacle
summary: >
  A warning sign and construction cones close the ego's lane; the ego changes to the
  neighbouring lane to pass them.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {remove_ego_lane: true}}  # RemoveRoadLane(the obstacle's lane)
actors:
  - behaviour: obstacle
    distance: $distance
    direction: $direction
    items:
      - {kind: sign, ahead: 0, lateral: 0.0}
      - {kind: cone, ahead: 3, lateral: 0.9}
      - {kind: cone, ahead: 3, lateral: -0.9}
      - {kind: cone, ahead: 6, lateral: 0.9}
      - {kind: cone, ahead: 6, lateral: 0.0}
      - {kind: cone, ahead: 6, lateral: -0.9}
      - {kind: cone, ahead: 10, lateral: 0.9}
      - {kind: cone, ahead: 10, lateral: -0.9}
flags: {timeout_scenario: true, end_after_trigger_m: 80}
