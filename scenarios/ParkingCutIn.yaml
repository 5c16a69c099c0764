type: ParkingCutIn
summary: >
  A car parked beside the ego's lane pulls out into it just in front of the ego, which must brake.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route, parking_lane: true,
       left_parking_lane: true, ego_lane: {param: direction, left: 1, right: 0, default: 0}}
background: {activity: {leave_space_m: 10}}  # LeaveSpaceInFront(cut-in distance + 10)
actors:
  # upstream: a parked car 28 m past the trigger hides the one 35 m past it, which pulls out when
  # the ego is 2.35 s (or 10 m) from its spot
  - behaviour: obstacle
    distance: 28
    direction: $direction
    items: [{kind: car, lateral: 3.0}]
  - behaviour: cut_in
    direction: $direction
    lateral: 3.0
    distance: 35
    start_tta_s: 2.35
    start_within_m: 10
    speed: 6.0
    duration: 2.5
flags: {timeout_scenario: true}
