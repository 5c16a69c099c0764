type: OppositeVehicleTakingPriority
summary: >
  At an unsignalised junction where the ego has the right of way, another vehicle takes it and
  crosses the ego's path; the ego must brake.
road: {template: junction, control: priority, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: priority_runner, kind: car, direction: $direction, speed: 11.0, spawn_within_s: 3.5}
flags: {timeout_scenario: true}
