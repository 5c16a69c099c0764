type: InterurbanActorFlow
summary: >
  The ego leaves an interurban road with a left turn, across a fast oncoming flow.
road: {template: junction, control: priority, lanes: 1, ego_major: true, ego_turn: left, speed_limit: 16.7}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: actor_flow, edges: [opposite_in, approach_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
