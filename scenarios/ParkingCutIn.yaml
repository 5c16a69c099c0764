type: ParkingCutIn
summary: >
  A car parked beside the ego's lane pulls out into it just in front of the ego, which must brake.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route, parking_lane: true,
       ego_lane: {param: direction, left: 0, right: 0, default: 0}}
background: {vehicles_per_hour: 100}
actors:
  - behaviour: cut_in
    direction: $direction
    lateral: 3.0
    distance: 35
    start_gap: 24
    speed: 6.0
    duration: 2.5
flags: {timeout_scenario: true}
