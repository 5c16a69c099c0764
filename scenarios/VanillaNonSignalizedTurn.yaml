type: VanillaNonSignalizedTurn
summary: >
  A plain turn at an unsignalised junction, from the major road; no adversary.
road: {template: junction, control: priority, lanes: 1, ego_major: true, ego_turn: route, approach: 5, speed_limit: 13.9}
background: {activity: {}}
