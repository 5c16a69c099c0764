name: mini54
description: >
  The 54 routes of the CaAD paper's Bench2Drive-mini split (table A1), in that order.
routes:
  - id: "1711"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 15
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"direction": "left"}
    seed: 1711
  - id: "1773"
    scenario_type: ParkedObstacle
    town: Town12
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "40", "speed": "43"}
    seed: 1773
  - id: "1790"
    scenario_type: HazardAtSideLane
    town: Town12
    weather_id: 8
    length_m: 120.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"bicycle_drive_distance": "75", "bicycle_speed": "11", "distance": "44", "speed": "59"}
    seed: 1790
  - id: "1825"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "43", "frequency": {"from": "70", "to": "149"}}
    seed: 1825
  - id: "1852"
    scenario_type: AccidentTwoWays
    town: Town12
    weather_id: 0
    length_m: 134.0
    turn_deg: 1.0
    trigger_at_m: 12.0
    params: {"distance": "44", "frequency": {"from": "32", "to": "184"}}
    seed: 1852
  - id: "1956"
    scenario_type: ParkingExit
    town: Town12
    weather_id: 0
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "9", "direction": "right", "front_vehicle_distance": "9"}
    seed: 1956
  - id: "2050"
    scenario_type: SignalizedJunctionRightTurn
    town: Town12
    weather_id: 8
    length_m: 74.0
    turn_deg: -90.0
    trigger_at_m: 6.0
    params: {"flow_speed": "13", "source_dist_interval": {"from": "24", "to": "26"}}
    seed: 2050
  - id: "2082"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 22
    length_m: 78.4
    turn_deg: 90.0
    trigger_at_m: 3.9
    params: {"direction": "opposite"}
    seed: 2082
  - id: "2084"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 23
    length_m: 73.8
    turn_deg: 91.0
    trigger_at_m: 6.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "15", "to": "26"}}
    seed: 2084
  - id: "2115"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town12
    weather_id: 3
    length_m: 68.3
    turn_deg: -91.0
    trigger_at_m: 2.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "21", "to": "26"}}
    seed: 2115
  - id: "2127"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 15
    length_m: 72.8
    turn_deg: 90.0
    trigger_at_m: 2.0
    params: {"direction": "right"}
    seed: 2127
  - id: "2144"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 6
    length_m: 71.2
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {}
    seed: 2144
  - id: "2164"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 0
    length_m: 69.9
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 2164
  - id: "2201"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 11
    length_m: 78.5
    turn_deg: 91.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "920.4", "y": "3670.7", "z": "370.8"}, "flow_speed": "17", "source_dist_interval": {"from": "30", "to": "38"}, "start_actor_flow": {"x": "913.1", "y": "3715.6", "z": "370.7"}}
    seed: 2201
  - id: "2204"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 14
    length_m: 69.8
    turn_deg: -61.0
    trigger_at_m: 4.0
    params: {}
    seed: 2204
  - id: "2273"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 5
    length_m: 138.4
    turn_deg: -13.0
    trigger_at_m: 2.0
    params: {"end_actor_flow": {"x": "3935.9", "y": "2867.1", "z": "369.5"}, "flow_speed": "9", "source_dist_interval": {"from": "16", "to": "33"}, "start_actor_flow": {"x": "3941.0", "y": "2722.0", "z": "369.6"}}
    seed: 2273
  - id: "2373"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 1
    length_m: 60.8
    turn_deg: 89.0
    trigger_at_m: 4.0
    params: {}
    seed: 2373
  - id: "2390"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 18
    length_m: 59.7
    turn_deg: -90.0
    trigger_at_m: 4.0
    params: {}
    seed: 2390
  - id: "2416"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 18
    length_m: 51.8
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 2416
  - id: "2509"
    scenario_type: ConstructionObstacle
    town: Town12
    weather_id: 7
    length_m: 135.1
    turn_deg: 6.0
    trigger_at_m: 10.1
    params: {"direction": "right", "distance": "45", "speed": "50"}
    seed: 2509
  - id: "2534"
    scenario_type: Accident
    town: Town12
    weather_id: 6
    length_m: 134.1
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "40", "speed": "57"}
    seed: 2534
  - id: "2664"
    scenario_type: ParkedObstacleTwoWays
    town: Town12
    weather_id: 6
    length_m: 134.1
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "44", "frequency": {"from": "31", "to": "151"}}
    seed: 2664
  - id: "2709"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 25
    length_m: 134.6
    turn_deg: 5.0
    trigger_at_m: 10.1
    params: {"direction": "right", "distance": "42"}
    seed: 2709
  - id: "2790"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 2
    length_m: 100.3
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "60", "offset": "0.27"}
    seed: 2790
  - id: "3086"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 12
    length_m: 78.8
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "1012.2", "y": "5002.2", "z": "371.4"}, "flow_speed": "8", "source_dist_interval": {"from": "15", "to": "29"}, "start_actor_flow": {"x": "964.2", "y": "5002.3", "z": "371.4"}}
    seed: 3086
  - id: "3248"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 19
    length_m: 134.0
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"crossing_angle": "10", "direction": "right", "distance": "41"}
    seed: 3248
  - id: "3364"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 5
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "27"}
    seed: 3364
  - id: "3436"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town13
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"bicycle_drive_distance": "116", "bicycle_speed": "9", "distance": "44", "frequency": "85"}
    seed: 3436
  - id: "3464"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 1
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"distance": "37", "frequency": {"from": "36", "to": "89"}}
    seed: 3464
  - id: "3540"
    scenario_type: HardBreakRoute
    town: Town13
    weather_id: 25
    length_m: 136.2
    turn_deg: 80.0
    trigger_at_m: 12.2
    params: {}
    seed: 3540
  - id: "3561"
    scenario_type: ControlLoss
    town: Town13
    weather_id: 20
    length_m: 133.2
    turn_deg: -31.0
    trigger_at_m: 14.0
    params: {}
    seed: 3561
  - id: "3936"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 13
    length_m: 77.8
    turn_deg: 90.0
    trigger_at_m: 10.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "15", "to": "25"}}
    seed: 3936
  - id: "14194"
    scenario_type: PedestrianCrossing
    town: Town12
    weather_id: 1
    length_m: 75.7
    turn_deg: 0.0
    trigger_at_m: 6.0
    params: {}
    seed: 14194
  - id: "14842"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 25
    length_m: 53.9
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 14842
  - id: "17563"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 12
    length_m: 117.2
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 17563
  - id: "17752"
    scenario_type: DynamicObjectCrossing
    town: Town12
    weather_id: 19
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "11", "direction": "right", "distance": "42"}
    seed: 17752
  - id: "23658"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 2
    length_m: 105.6
    turn_deg: -65.0
    trigger_at_m: 0.0
    params: {"end_actor_flow": {"x": "-819.5", "y": "4735.0", "z": "369.4"}, "flow_speed": "14", "source_dist_interval": {"from": "17", "to": "36"}, "start_actor_flow": {"x": "-819.3", "y": "4851.7", "z": "372.8"}}
    seed: 23658
  - id: "23695"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 19
    length_m: 154.2
    turn_deg: -25.0
    trigger_at_m: 8.0
    params: {"direction": "right", "end_actor_flow": {"x": "-3653.7", "y": "-2851.2", "z": "161.4"}, "flow_speed": "17", "source_dist_interval": {"from": "42", "to": "84"}, "start_actor_flow": {"x": "-3799.9", "y": "-2851.2", "z": "163.5"}}
    seed: 23695
  - id: "23771"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town12
    weather_id: 0
    length_m: 145.9
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {"end_actor_flow": {"x": "1171.0", "y": "3102.7", "z": "365.5"}, "flow_speed": "10", "source_dist_interval": {"from": "11", "to": "33"}, "start_actor_flow": {"x": "1013.3", "y": "3135.6", "z": "363.8"}}
    seed: 23771
  - id: "23901"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 18
    length_m: 159.4
    turn_deg: 20.0
    trigger_at_m: 8.0
    params: {"end_actor_flow": {"x": "-2590.6", "y": "5905.5", "z": "157.4"}, "flow_speed": "16", "source_dist_interval": {"from": "53", "to": "78"}, "start_actor_flow": {"x": "-2425.4", "y": "5906.5", "z": "155.7"}}
    seed: 23901
  - id: "26458"
    scenario_type: T_Junction
    town: Town07
    weather_id: 8
    length_m: 72.6
    turn_deg: 89.0
    trigger_at_m: 22.0
    params: {}
    seed: 26458
  - id: "28087"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 8
    length_m: 75.2
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "19", "to": "26"}}
    seed: 28087
  - id: "28099"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 22
    length_m: 80.4
    turn_deg: 93.0
    trigger_at_m: 6.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "24", "to": "28"}}
    seed: 28099
  - id: "1792"
    scenario_type: HazardAtSideLane
    town: Town12
    weather_id: 18
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"bicycle_drive_distance": "101", "bicycle_speed": "6", "distance": "45", "speed": "44"}
    seed: 1792
  - id: "2086"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 0
    length_m: 74.0
    turn_deg: 108.0
    trigger_at_m: 4.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "24", "to": "25"}}
    seed: 2086
  - id: "2129"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 9
    length_m: 76.7
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"direction": "right"}
    seed: 2129
  - id: "2283"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 15
    length_m: 139.5
    turn_deg: -34.0
    trigger_at_m: 5.8
    params: {"end_actor_flow": {"x": "-2266.2", "y": "6294.0", "z": "378.3"}, "flow_speed": "9", "source_dist_interval": {"from": "14", "to": "38"}, "start_actor_flow": {"x": "-2188.5", "y": "6410.4", "z": "377.9"}}
    seed: 2283
  - id: "2539"
    scenario_type: Accident
    town: Town12
    weather_id: 11
    length_m: 134.4
    turn_deg: 3.0
    trigger_at_m: 14.2
    params: {"direction": "right", "distance": "43", "speed": "56"}
    seed: 2539
  - id: "2668"
    scenario_type: ParkedObstacleTwoWays
    town: Town12
    weather_id: 10
    length_m: 113.6
    turn_deg: -17.0
    trigger_at_m: 13.9
    params: {"distance": "43", "frequency": {"from": "33", "to": "133"}}
    seed: 2668
  - id: "26406"
    scenario_type: HardBreakRoute
    town: Town04
    weather_id: 1
    length_m: 146.0
    turn_deg: 41.0
    trigger_at_m: 13.1
    params: {}
    seed: 26406
  - id: "26956"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 26
    length_m: 70.1
    turn_deg: -88.0
    trigger_at_m: 10.0
    params: {"flow_speed": "12", "source_dist_interval": {"from": "22", "to": "38"}}
    seed: 26956
  - id: "27494"
    scenario_type: BlockedIntersection
    town: Town04
    weather_id: 9
    length_m: 81.9
    turn_deg: 62.0
    trigger_at_m: 9.7
    params: {}
    seed: 27494
  - id: "27532"
    scenario_type: BlockedIntersection
    town: Town11
    weather_id: 0
    length_m: 67.3
    turn_deg: -86.0
    trigger_at_m: 4.1
    params: {}
    seed: 27532
  - id: "28154"
    scenario_type: T_Junction
    town: Town10HD
    weather_id: 6
    length_m: 154.9
    turn_deg: -55.0
    trigger_at_m: 22.0
    params: {}
    seed: 28154
