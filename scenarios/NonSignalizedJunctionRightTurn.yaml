type: NonSignalizedJunctionRightTurn
summary: >
  A right turn from the minor road of an unsignalised junction into a lane where a flow comes from
  the left; the ego must wait for a gap.
road: {template: junction, control: priority, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: actor_flow, edges: [left_in, exit_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
