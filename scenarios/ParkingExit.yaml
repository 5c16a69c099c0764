type: ParkingExit
summary: >
  The ego starts in a parking spot between two parked cars and must pull out into the traffic of
  the lane beside it.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route, parking_lane: true,
       ego_lane: parking, lane_changes: [{after_m: 4, to: 0, length: 12}]}
background: {vehicles_per_hour: 250}
actors:
  - behaviour: obstacle
    from: start
    along: start_lane
    distance: 0
    direction: right
    items:
      - {kind: car, ahead: $front_vehicle_distance, ahead_offset: 4.8, lateral: 0.0}
      - {kind: car, ahead: $behind_vehicle_distance, sign: -1, ahead_offset: -4.8, lateral: 0.0}
flags: {timeout_scenario: true, end_after_trigger_m: 30}
