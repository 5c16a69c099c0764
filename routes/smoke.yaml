name: smoke
description: >
  Seven Bench2Drive routes of seven scenario types that together touch all five abilities;
  each entry carries its route's values from the Bench2Drive-220 table.
routes:
  - id: "1773"
    scenario_type: ParkedObstacle
    town: Town12
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "40", "speed": "43"}
    seed: 1773
  - id: "2273"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 5
    length_m: 138.4
    turn_deg: -13.0
    trigger_at_m: 2.0
    params: {"end_actor_flow": {"x": "3935.9", "y": "2867.1", "z": "369.5"}, "flow_speed": "9", "source_dist_interval": {"from": "16", "to": "33"}, "start_actor_flow": {"x": "3941.0", "y": "2722.0", "z": "369.6"}}
    seed: 2273
  - id: "3540"
    scenario_type: HardBreakRoute
    town: Town13
    weather_id: 25
    length_m: 136.2
    turn_deg: 80.0
    trigger_at_m: 12.2
    params: {}
    seed: 3540
  - id: "2373"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 1
    length_m: 60.8
    turn_deg: 89.0
    trigger_at_m: 4.0
    params: {}
    seed: 2373
  - id: "2416"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 18
    length_m: 51.8
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 2416
  - id: "2084"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 23
    length_m: 73.8
    turn_deg: 91.0
    trigger_at_m: 6.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "15", "to": "26"}}
    seed: 2084
  - id: "2790"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 2
    length_m: 100.3
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "60", "offset": "0.27"}
    seed: 2790
