type: InterurbanActorFlow
summary: >
  To leave the interurban road, the ego must cross the lane beside it, where a fast flow runs
  its way from behind.
# Upstream's flow travels the ego's way: its source is 21-25 m behind the ego and a lane to its
# left, its sink 84-135 m ahead (route 23901 shares trigger, source and sink with HighwayExit
# 24041). Mirrored here, as the template's exits leave to the right: the ego starts in the left
# lane and crosses the flow's right lane to the exit.
road: {template: highway_exit, lanes: 2, speed_limit: 16.7, exit_speed_limit: 13.9, ego_lane: 1,
       lane_changes: [{after_m: 10, to: 0}]}
background: {vehicles_per_hour: 60}
actors:
  - behaviour: actor_flow
    edges: [main_in, main_out]
    lane: 0
    speed: $flow_speed
    gap: $source_dist_interval
    blind: true
flags: {timeout_scenario: true}
