type: VanillaSignalizedTurnEncounterRedLight
summary: >
  A turn at a signalised junction; the ego's light turns red as it approaches, so it must stop at
  the line and go on green.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, approach: 5, speed_limit: 13.9}
background: {activity: {}}
actors:
  # upstream's TrafficLightFreezer (vanilla_turn.py). Upstream's trigger lies 4-7 m into the route,
  # where the ego is at the junction already; from the first step, it meets the same lights in time
  - {behaviour: traffic_light, from_start: true, freeze: [{ego: red, s: 5}, {ego: green}]}
