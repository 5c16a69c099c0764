type: VanillaNonSignalizedTurnEncounterStopsign
summary: >
  A turn from the minor road of a junction with a stop sign: the ego must come to a full stop at
  the line, then yield to the major road.
road: {template: junction, control: priority_stop, lanes: 1, ego_turn: route, approach: 5, speed_limit: 13.9}
background: {activity: {}}
