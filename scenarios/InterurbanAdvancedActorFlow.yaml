type: InterurbanAdvancedActorFlow
summary: >
  The ego joins an interurban road with a left turn: it crosses the flow coming from its left, then
  merges into the flow going its way.
road: {template: junction, control: priority, lanes: 1, ego_turn: left, speed_limit: 16.7}
background: {vehicles_per_hour: 0}
actors:
  - {behaviour: actor_flow, edges: [left_in, right_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
  - {behaviour: actor_flow, edges: [right_in, exit_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
