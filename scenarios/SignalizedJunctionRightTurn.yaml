type: SignalizedJunctionRightTurn
summary: >
  A right turn at a signalised junction into a lane where a flow comes from the left on a green of
  its own; the ego's light is red for 5 s after the trigger, then a permissive green, and it must
  fit into the flow.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: traffic_light, state: green, green_with: [left_in], red_s: 5}
  - {behaviour: actor_flow, edges: [left_in, exit_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
