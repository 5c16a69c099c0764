type: PedestrianCrossing
summary: >
  A group of pedestrians crosses the ego's road on the crosswalk at the junction's entry, as the ego
  comes up to it.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9, sidewalk: true}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: crossing, kind: pedestrian, before_junction: 3, direction: right, count: 3, speed: 1.5, start_gap: 45, start_lateral: 5.5, end_lateral: 6.5}
flags: {timeout_scenario: true}
