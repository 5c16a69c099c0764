type: OppositeVehicleTakingPriority
summary: >
  At an unsignalised junction where the ego has the right of way, an emergency vehicle takes it,
  going straight across the ego's path at 60 km/h; the ego must brake.
road: {template: junction, control: priority, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: priority_runner, kind: emergency, direction: $direction, speed: 16.7, stand_m: 30, start_tta_s: 2.2, start_within_m: 12}
flags: {timeout_scenario: true}
