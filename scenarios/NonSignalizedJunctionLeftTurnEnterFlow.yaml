type: NonSignalizedJunctionLeftTurnEnterFlow
summary: >
  A left turn from the minor road of an unsignalised junction that must merge into a flow on the
  road it turns onto.
road: {template: junction, control: priority, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: actor_flow, edges: [opposite_in, exit_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
