type: EnterActorFlow
summary: >
  From a side road, the ego turns onto a road with a dense, continuous flow and must merge into it.
road: {template: junction, control: priority, lanes: 2, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: actor_flow, edges: [feeder_in, exit_out], lane: 0, speed: $flow_speed, gap: $source_dist_interval, blind: true}
  - {behaviour: actor_flow, edges: [feeder_in, exit_out], lane: 1, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
