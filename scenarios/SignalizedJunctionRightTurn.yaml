type: SignalizedJunctionRightTurn
summary: >
  A right turn at a signalised junction into a lane where a flow comes from the left, disregarding
  its light; the ego must fit in.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: right, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: traffic_light, state: green, initial: green, hold_s: 60}
  - {behaviour: actor_flow, edges: [W_in, E_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, ignore_lights: true}
flags: {timeout_scenario: true}
