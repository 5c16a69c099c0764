type: VanillaSignalizedTurnEncounterGreenLight
summary: >
  A turn at a signalised junction whose light is green for the ego as it arrives.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, approach: 5, speed_limit: 13.9}
background: {activity: {}}
actors:
  # upstream's TrafficLightFreezer (vanilla_turn.py). Upstream's trigger lies 4-7 m into the route,
  # where the ego is at the junction already; from the first step, it meets the same lights in time
  - {behaviour: traffic_light, from_start: true, freeze: [{ego: green, s: 5}, {ego: red, s: 5}]}
