type: T_Junction
summary: >
  A turn at a signalised T-junction; no special actors, only the light and the traffic.
road: {template: junction, control: traffic_light, lanes: 1, ego_turn: route, speed_limit: 13.9, arms: [W, E, S]}
background: {activity: {}}
