type: CrossingBicycleFlow
summary: >
  The ego turns left at a junction across a bike lane with a continuous flow of oncoming cyclists,
  and must yield to them.
road: {template: junction, control: priority, lanes: 1, ego_major: true, ego_turn: left, speed_limit: 13.9, bike_lane: true}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: actor_flow, edges: [E_in, W_out], lane: 0, vtype: sc_bicycle, speed: $flow_speed, gap: $source_dist_interval}
flags: {timeout_scenario: true}
