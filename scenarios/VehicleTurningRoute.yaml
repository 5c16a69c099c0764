type: VehicleTurningRoute
summary: >
  Right after the ego turns at a junction, a cyclist crosses the road in front of it.
road: {template: junction, control: traffic_light, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: crossing, kind: bicycle, after_junction: 11, direction: right, speed: 1.8, start_tta_s: 1.8, start_within_m: 6, start_lateral: 4.0, end_lateral: 7.0}
flags: {timeout_scenario: true}
