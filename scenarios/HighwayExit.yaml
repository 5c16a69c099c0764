type: HighwayExit
summary: >
  To take the exit, the ego must cross the motorway's right lane, where a fast flow of vehicles
  runs.
road: {template: highway_exit, lanes: 2, speed_limit: 22.0, ego_lane: 1, lane_changes: [{after_m: 20, to: 0}]}
background: {vehicles_per_hour: 150}
actors:
  - behaviour: actor_flow
    edges: [main_in, main_out]
    lane: 0
    speed: $flow_speed
    gap: $source_dist_interval
    blind: true
flags: {timeout_scenario: true}
