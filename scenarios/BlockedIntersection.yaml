type: BlockedIntersection
summary: >
  Just after the ego turns at a junction, a stopped vehicle blocks its exit; the ego must stop and
  wait until it drives off.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - behaviour: obstacle
    from: junction_exit
    distance: 6
    direction: right
    release_after_s: 6
    items: [{kind: car, ahead: 0, lateral: 0.0}]
flags: {timeout_scenario: true}
