type: ParkedObstacle
summary: >
  A vehicle parked badly blocks the ego's lane; the ego changes to the neighbouring lane to pass it.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront
actors:
  - behaviour: obstacle
    distance: $distance     # m past the trigger point
    direction: $direction   # the side of the lane it leans to
    items: [{kind: car, ahead: 0, lateral: 0.3}]
flags: {timeout_scenario: true, end_after_trigger_m: 70}
