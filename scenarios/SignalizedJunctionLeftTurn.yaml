type: SignalizedJunctionLeftTurn
summary: >
  A left turn at a signalised junction across a continuous oncoming flow that has green; the ego's
  light is red for 5 s after the trigger, then a permissive green, and it must wait for a gap.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: traffic_light, state: green, green_with: [opposite_in], red_s: 5}
  - {behaviour: actor_flow, edges: [opposite_in, approach_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
