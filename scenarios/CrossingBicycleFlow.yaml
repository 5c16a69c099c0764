type: CrossingBicycleFlow
summary: >
  The ego turns left at a junction across a bike lane with a continuous flow of oncoming cyclists,
  and must yield to them. The cyclists ignore the lights and the cars; at the trigger every light
  turns red for 5 s, then only the ego's turns green.
road: {template: junction, control: traffic_light, lanes: 1, ego_major: true, ego_turn: route, speed_limit: 13.9, bike_lane: true}
background: {vehicles_per_hour: 60}
actors:
  # TrafficLightFreezer: every light red for green_light_delay (5 s), then the ego's green
  - {behaviour: traffic_light, state: green, freeze: [{ego: red, s: 5}, {ego: green}]}
  # BicycleFlow: BasicAgents that ignore lights and vehicles, for good
  - {behaviour: actor_flow, edges: [opposite_in, approach_out], lane: 0, vtype: sc_bicycle, speed: $flow_speed,
     gap: $source_dist_interval, blind: true, wakes: false}
flags: {timeout_scenario: true}
