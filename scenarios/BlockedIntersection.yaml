type: BlockedIntersection
summary: >
  Just after the ego turns at a junction, a stopped vehicle blocks its exit; the ego must stop and
  wait until it drives off, 10 s after the ego came within 13 m of it.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - behaviour: obstacle
    from: junction_exit
    distance: 6
    direction: right
    release_after_s: 10
    release_within_m: 13
    items: [{kind: car, ahead: 0, lateral: 0.0}]
flags: {timeout_scenario: true}
