type: OppositeVehicleRunningRedLight
summary: >
  At a signalised junction where the ego has green, an emergency vehicle runs its red light, going
  straight across the ego's path at 60 km/h; the ego must brake.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: traffic_light, state: green, initial: green, hold_s: 60}
  - {behaviour: priority_runner, kind: emergency, direction: $direction, speed: 16.7, stand_m: 30, start_tta_s: 2.2, start_within_m: 12}
flags: {timeout_scenario: true}
