type: DynamicObjectCrossing
summary: >
  A pedestrian steps out from behind a roadside advertisement and crosses in front of the ego,
  which must brake.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route, sidewalk: true}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront
actors:
  - behaviour: obstacle
    distance: $distance
    direction: $direction
    items: [{kind: advertisement, ahead: -2.0, lateral: 4.2}]
  - behaviour: crossing
    kind: pedestrian
    distance: $distance
    direction: $direction
    crossing_angle: $crossing_angle
    speed: 2.0
    start_lateral: 4.0
    start_tta_s: 2.1  # upstream's reaction time
    start_tta_per_5deg_s: 0.1
    start_within_m: 6
flags: {timeout_scenario: true}
