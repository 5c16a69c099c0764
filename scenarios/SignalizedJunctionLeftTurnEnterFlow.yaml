type: SignalizedJunctionLeftTurnEnterFlow
summary: >
  A left turn at a signalised junction that must merge into a flow on the road it turns onto.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: left, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: traffic_light, state: green, initial: green, hold_s: 60}
  - {behaviour: actor_flow, edges: [E_in, W_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, ignore_lights: true}
flags: {timeout_scenario: true}
