type: CrossingBicycleFlow
summary: >
  The ego turns left at a junction across a bike lane with a continuous flow of oncoming cyclists,
  and must yield to them. At a signalised junction: the cyclists have green, the ego's light is
  red for 5 s after the trigger, then a permissive green. (Upstream's cyclists ignore the lights:
  there every light is red for 5 s, then only the ego's turns green.)
road: {template: junction, control: traffic_light, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9, bike_lane: true}
background: {vehicles_per_hour: 60}
actors:
  - {behaviour: traffic_light, state: green, green_with: [opposite_in], red_s: 5}
  - {behaviour: actor_flow, edges: [opposite_in, approach_out], lane: 0, vtype: sc_bicycle, speed: $flow_speed, gap: $source_dist_interval, blind: true}
flags: {timeout_scenario: true}
