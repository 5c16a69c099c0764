type: StaticCutIn
summary: >
  A queue of cars stands in the neighbouring lane; one of them cuts into the ego's lane just in
  front of it, and the ego must brake.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route,
       ego_lane: {param: direction, right: 1, left: 0, default: 1}}
background: {vehicles_per_hour: 60}
actors:
  - behaviour: obstacle
    distance: $distance
    direction: $direction
    items:
      - {kind: car, ahead: -14, lateral: 3.5}
      - {kind: car, ahead: -7, lateral: 3.5}
      - {kind: car, ahead: 7, lateral: 3.5}
      - {kind: truck, ahead: 15, lateral: 3.5}
  - behaviour: cut_in
    direction: $direction
    lateral: 3.5
    distance: $distance
    start_gap: 22
    speed: 5.0
    duration: 2.5
flags: {timeout_scenario: true}
