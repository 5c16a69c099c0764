type: Accident
summary: >
  A police car and two crashed cars block the ego's lane; the ego changes to the neighbouring lane
  to pass them.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront(distance + the cars + 20)
actors:
  - behaviour: obstacle
    distance: $distance
    direction: $direction
    items:
      - {kind: police, ahead: 0, lateral: 0.2}
      - {kind: car, ahead: 7, lateral: 0.4, yaw_deg: 25}
      - {kind: car, ahead: 13, lateral: 0.1, yaw_deg: -15}
flags: {timeout_scenario: true, end_after_trigger_m: 80}
