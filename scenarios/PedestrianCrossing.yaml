type: PedestrianCrossing
summary: >
  A group of pedestrians crosses the ego's road on the crosswalk at the junction's entry, as the ego
  comes up to it.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9, sidewalk: true}
background: {vehicles_per_hour: 60}
actors:
  # upstream: InTimeToArrivalToLocation(3.5 s) or 12 m on the crosswalk; each walker 1.3-2.0 m/s after 0-1.5 s idle
  - {behaviour: crossing, kind: pedestrian, before_junction: 3, direction: right, count: 3, speed: {from: 1.3, to: 2.0},
     idle_s: {from: 0.0, to: 1.5}, start_tta_s: 3.5, start_within_m: 12, start_lateral: 5.5, end_lateral: 6.5}
flags: {timeout_scenario: true}
