type: ParkingCrossingPedestrian
summary: >
  A pedestrian walks out from behind a car parked at the roadside and crosses in front of the
  ego, which must brake.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route, parking_lane: true, sidewalk: true}
background: {activity: {leave_space_m: 15}}  # LeaveSpaceInFront(the parked car + 15)
actors:
  - behaviour: obstacle
    distance: $distance
    direction: $direction
    items: [{kind: car, ahead: -3.0, lateral: 3.0}]
  - behaviour: crossing
    kind: pedestrian
    distance: $distance
    direction: $direction
    crossing_angle: $crossing_angle
    speed: 2.0
    start_lateral: 3.5  # one lane width, as upstream
    start_tta_s: 2.15  # upstream's reaction time
    start_tta_per_5deg_s: 0.1
    start_within_m: 6
flags: {timeout_scenario: true}
