type: SequentialLaneChange
summary: >
  The route asks for two lane changes in a row on a three-lane road; no adversary.
road: {template: road, lanes: 3, opposite_lanes: 1, speed_limit: 13.9, curve: route,
       lane_changes: [{after_m: 25, to: 1}, {after_m: 70, to: 2}]}
background: {activity: {}}
