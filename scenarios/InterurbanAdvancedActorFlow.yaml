type: InterurbanAdvancedActorFlow
summary: >
  The ego joins an interurban road from a slip road: it crosses the flow in the road's right lane
  and merges into the flow in the lane beyond it, both running its way.
# Upstream's route XML (23695, 24071): the ego starts on the on-ramp of HighwayCutIn 3813, about
# 20 m right of flow 1, meets its lane at 24-65 degrees (the route's turn) and ends 3.5 m to its
# left with its heading. Flow 2 runs in that lane, the ego's way here (see docs/scenarios.md).
road: {template: highway, lanes: 2, speed_limit: 16.7, ramp_speed_limit: 11.1, ramp_angle_deg: route,
       weave_length: 130, merge_at: 25, ego_end_lane: 1}
background: {vehicles_per_hour: 0}
actors:
  - {behaviour: actor_flow, edges: [main_in, weave, main_out], lanes: [0, 1, 0], speed: $flow_speed, gap: $source_dist_interval, blind: true}
  - {behaviour: actor_flow, edges: [main_in, weave, main_out], lanes: [1, 2, 1], speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
