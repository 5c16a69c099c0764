type: StaticCutIn
summary: >
  A queue of cars stands in the neighbouring lane; one of them cuts into the ego's lane just in
  front of it, and the ego must brake.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route,
       ego_lane: {param: direction, right: 1, left: 0, default: 1}}
background: {activity: {leave_space_m: 10}}  # LeaveSpaceInFront(the parked row)
actors:
  # upstream: two parked cars 11 m apart, the cut-in car 11 m on, three more beyond it
  - behaviour: obstacle
    distance: $distance
    direction: $direction
    items:
      - {kind: car, ahead: 0, lateral: 3.5}
      - {kind: car, ahead: 11, lateral: 3.5}
      - {kind: car, ahead: 33, lateral: 3.5}
      - {kind: car, ahead: 44, lateral: 3.5}
      - {kind: car, ahead: 55, lateral: 3.5}
  - behaviour: cut_in
    direction: $direction
    lateral: 3.5
    distance: $distance
    ahead: 22
    start_tta_s: 2.7  # upstream's reaction time, or within 15 m
    start_within_m: 15
    speed: 16.7  # then on at 60 km/h
    duration: 3.0
flags: {timeout_scenario: true}
