type: HazardAtSideLane
summary: >
  Two slow cyclists ride at the right edge of the ego's lane; the ego overtakes them.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {leave_space_m: 20}}  # LeaveSpaceInFront(distance + the riders + 20)
actors:
  - behaviour: side_riders
    distance: $distance
    speed_kmh: $bicycle_speed
    drive_distance: $bicycle_drive_distance
    count: 2
flags: {timeout_scenario: true, end_after_trigger_m: 90}
