type: VanillaSignalizedTurnEncounterRedLight
summary: >
  A turn at a signalised junction; the ego's light turns red as it approaches, so it must stop at
  the line and go on green.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9}
background: {vehicles_per_hour: 150}
actors:
  - behaviour: traffic_light
    state: red
    hold_s: 12
