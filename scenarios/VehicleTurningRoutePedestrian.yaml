type: VehicleTurningRoutePedestrian
summary: >
  Right after the ego turns at a junction, a pedestrian crosses the road in front of it.
road: {template: junction, control: traffic_light, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: crossing, kind: pedestrian, after_junction: 0.5, direction: outside_of_turn, speed: 1.8, start_tta_s: 2.2, start_within_m: 6, start_lateral: 4.5, end_lateral: 6.0}
flags: {timeout_scenario: true}
