type: ParkingExit
summary: >
  The ego starts in a parking spot between two parked cars and must pull out into the traffic of
  the lane beside it.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 13.9, curve: route, parking_lane: true,
       ego_lane: parking, lane_changes: [{after_m: 0, to: 0, length: 9}]}  # out of the spot at once
background: {activity: {spawn_dist: 25}}  # ChangeRoadBehavior(spawn_dist=25)
actors:
  # upstream: the parked cars' centres front_/behind_vehicle_distance (9 m) from the ego's centre
  - behaviour: obstacle
    from: start
    along: start_lane
    distance: 0
    direction: right
    items:
      - {kind: car, ahead: $front_vehicle_distance, lateral: 0.0}
      - {kind: car, ahead: $behind_vehicle_distance, sign: -1, lateral: 0.0}
  # the car on the driving lane beside the ego's spot, which drives off on autopilot (50 m, then gone)
  - {behaviour: drive_off, drive_m: 50}
flags: {timeout_scenario: true, end_after_trigger_m: 30}
