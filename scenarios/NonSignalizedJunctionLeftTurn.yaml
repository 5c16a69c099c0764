type: NonSignalizedJunctionLeftTurn
summary: >
  An unprotected left turn from the major road of an unsignalised junction across a continuous
  oncoming flow; the ego must wait for a gap.
road: {template: junction, control: priority, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 100}
actors:
  - behaviour: actor_flow
    edges: [opposite_in, approach_out]
    lane: 0
    speed: $flow_speed
    gap: $source_dist_interval
    blind: true
flags: {timeout_scenario: true}
