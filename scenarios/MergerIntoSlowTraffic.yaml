type: MergerIntoSlowTraffic
summary: >
  The ego comes down an on-ramp and must merge into a slow, dense flow on the motorway's right lane.
road: {template: highway, lanes: 2, speed_limit: 25.0, ramp_speed_limit: 16.7, weave_length: 130, merge_at: 50}
background: {vehicles_per_hour: 250}
actors:
  - behaviour: actor_flow
    edges: [main_in, weave, main_out]
    lanes: [0, 1, 0]
    speed: $flow_speed
    gap: $source_dist_interval
    blind: true
flags: {timeout_scenario: true}
