type: VanillaSignalizedTurnEncounterGreenLight
summary: >
  A turn at a signalised junction whose light is green for the ego as it arrives.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 150}
actors:
  - {behaviour: traffic_light, state: green, initial: green, hold_s: 25}
