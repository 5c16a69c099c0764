type: VehicleTurningRoutePedestrian
summary: >
  Right after the ego turns at a junction, a pedestrian crosses the road in front of it.
road: {template: junction, control: traffic_light, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: crossing, kind: pedestrian, after_junction: 6, direction: right, speed: 1.8, start_gap: 20, start_lateral: 4.5, end_lateral: 6.0}
flags: {timeout_scenario: true}
