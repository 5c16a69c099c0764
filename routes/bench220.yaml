name: bench220
description: >
  All 220 Bench2Drive evaluation routes (leaderboard/data/bench2drive220.xml), in file order;
  each entry carries its route's type, length, turn, trigger distance and parameters.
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
  - id: "1792"
    scenario_type: HazardAtSideLane
    town: Town12
    weather_id: 18
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"bicycle_drive_distance": "101", "bicycle_speed": "6", "distance": "45", "speed": "44"}
    seed: 1792
  - id: "1825"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "43", "frequency": {"from": "70", "to": "149"}}
    seed: 1825
  - id: "1833"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 7
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"distance": "45", "frequency": {"from": "66", "to": "129"}}
    seed: 1833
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
  - id: "2086"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 0
    length_m: 74.0
    turn_deg: 108.0
    trigger_at_m: 4.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "24", "to": "25"}}
    seed: 2086
  - id: "2091"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 5
    length_m: 72.7
    turn_deg: 90.0
    trigger_at_m: 0.0
    params: {"flow_speed": "11", "source_dist_interval": {"from": "24", "to": "29"}}
    seed: 2091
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
  - id: "2129"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 9
    length_m: 76.7
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"direction": "right"}
    seed: 2129
  - id: "2143"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 5
    length_m: 73.8
    turn_deg: 88.0
    trigger_at_m: 8.0
    params: {"direction": "right"}
    seed: 2143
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
  - id: "2215"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 25
    length_m: 69.3
    turn_deg: -90.0
    trigger_at_m: 3.9
    params: {}
    seed: 2215
  - id: "2273"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 5
    length_m: 138.4
    turn_deg: -13.0
    trigger_at_m: 2.0
    params: {"end_actor_flow": {"x": "3935.9", "y": "2867.1", "z": "369.5"}, "flow_speed": "9", "source_dist_interval": {"from": "16", "to": "33"}, "start_actor_flow": {"x": "3941.0", "y": "2722.0", "z": "369.6"}}
    seed: 2273
  - id: "2283"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 15
    length_m: 139.5
    turn_deg: -34.0
    trigger_at_m: 5.8
    params: {"end_actor_flow": {"x": "-2266.2", "y": "6294.0", "z": "378.3"}, "flow_speed": "9", "source_dist_interval": {"from": "14", "to": "38"}, "start_actor_flow": {"x": "-2188.5", "y": "6410.4", "z": "377.9"}}
    seed: 2283
  - id: "2286"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 18
    length_m: 106.1
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"end_location": {"x": "4073.9", "y": "4160.6", "z": "369.1"}, "other_actor_location": {"x": "4070.3", "y": "4102.2", "z": "369.2"}}
    seed: 2286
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
  - id: "2397"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 25
    length_m: 60.5
    turn_deg: -90.0
    trigger_at_m: 4.0
    params: {}
    seed: 2397
  - id: "2403"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 5
    length_m: 62.2
    turn_deg: -93.0
    trigger_at_m: 4.0
    params: {}
    seed: 2403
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
  - id: "2513"
    scenario_type: ConstructionObstacle
    town: Town12
    weather_id: 11
    length_m: 134.0
    turn_deg: -1.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "45", "speed": "55"}
    seed: 2513
  - id: "2534"
    scenario_type: Accident
    town: Town12
    weather_id: 6
    length_m: 134.1
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "40", "speed": "57"}
    seed: 2534
  - id: "2539"
    scenario_type: Accident
    town: Town12
    weather_id: 11
    length_m: 134.4
    turn_deg: 3.0
    trigger_at_m: 14.2
    params: {"direction": "right", "distance": "43", "speed": "56"}
    seed: 2539
  - id: "2554"
    scenario_type: ParkedObstacle
    town: Town12
    weather_id: 0
    length_m: 134.0
    turn_deg: 1.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "42", "speed": "59"}
    seed: 2554
  - id: "2606"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 0
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"distance": "45", "frequency": {"from": "48", "to": "200"}}
    seed: 2606
  - id: "2643"
    scenario_type: AccidentTwoWays
    town: Town12
    weather_id: 11
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "43", "frequency": {"from": "63", "to": "119"}}
    seed: 2643
  - id: "2664"
    scenario_type: ParkedObstacleTwoWays
    town: Town12
    weather_id: 6
    length_m: 134.1
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "44", "frequency": {"from": "31", "to": "151"}}
    seed: 2664
  - id: "2668"
    scenario_type: ParkedObstacleTwoWays
    town: Town12
    weather_id: 10
    length_m: 113.6
    turn_deg: -17.0
    trigger_at_m: 13.9
    params: {"distance": "43", "frequency": {"from": "33", "to": "133"}}
    seed: 2668
  - id: "2709"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 25
    length_m: 134.6
    turn_deg: 5.0
    trigger_at_m: 10.1
    params: {"direction": "right", "distance": "42"}
    seed: 2709
  - id: "2715"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 5
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "41"}
    seed: 2715
  - id: "2790"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 2
    length_m: 100.3
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "60", "offset": "0.27"}
    seed: 2790
  - id: "2802"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 14
    length_m: 114.0
    turn_deg: -1.0
    trigger_at_m: 10.0
    params: {"distance": "51", "offset": "0.34"}
    seed: 2802
  - id: "2844"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 3
    length_m: 78.0
    turn_deg: 1.0
    trigger_at_m: 6.0
    params: {"direction": "left"}
    seed: 2844
  - id: "2847"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 7
    length_m: 84.0
    turn_deg: 1.0
    trigger_at_m: 6.0
    params: {"direction": "left"}
    seed: 2847
  - id: "2881"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 15
    length_m: 73.6
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "21", "to": "30"}}
    seed: 2881
  - id: "2903"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town12
    weather_id: 11
    length_m: 78.1
    turn_deg: -89.0
    trigger_at_m: 4.0
    params: {"flow_speed": "14", "source_dist_interval": {"from": "22", "to": "26"}}
    seed: 2903
  - id: "2913"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 21
    length_m: 74.7
    turn_deg: 91.0
    trigger_at_m: 4.0
    params: {"direction": "right"}
    seed: 2913
  - id: "2943"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 25
    length_m: 71.2
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 2943
  - id: "2989"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 19
    length_m: 71.1
    turn_deg: -89.0
    trigger_at_m: 8.0
    params: {}
    seed: 2989
  - id: "3048"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 0
    length_m: 163.8
    turn_deg: -24.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "914.7", "y": "3119.4", "z": "363.3"}, "flow_speed": "9", "source_dist_interval": {"from": "15", "to": "36"}, "start_actor_flow": {"x": "749.6", "y": "3103.2", "z": "361.8"}}
    seed: 3048
  - id: "3072"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 23
    length_m: 138.0
    turn_deg: 1.0
    trigger_at_m: 8.0
    params: {"end_location": {"x": "612.3", "y": "3078.8", "z": "361.8"}, "other_actor_location": {"x": "704.2", "y": "3066.0", "z": "361.8"}}
    seed: 3072
  - id: "3074"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 0
    length_m: 107.5
    turn_deg: 0.0
    trigger_at_m: 2.0
    params: {"end_location": {"x": "-819.6", "y": "4648.0", "z": "368.7"}, "other_actor_location": {"x": "-805.2", "y": "4707.5", "z": "369.1"}}
    seed: 3074
  - id: "3080"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 6
    length_m: 137.0
    turn_deg: 1.0
    trigger_at_m: 6.0
    params: {"end_location": {"x": "613.3", "y": "3078.8", "z": "361.8"}, "other_actor_location": {"x": "704.2", "y": "3066.0", "z": "361.8"}}
    seed: 3080
  - id: "3086"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 12
    length_m: 78.8
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "1012.2", "y": "5002.2", "z": "371.4"}, "flow_speed": "8", "source_dist_interval": {"from": "15", "to": "29"}, "start_actor_flow": {"x": "964.2", "y": "5002.3", "z": "371.4"}}
    seed: 3086
  - id: "3090"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 8
    length_m: 79.0
    turn_deg: 91.0
    trigger_at_m: 8.0
    params: {"end_actor_flow": {"x": "1774.6", "y": "5000.3", "z": "367.4"}, "flow_speed": "10", "source_dist_interval": {"from": "10", "to": "29"}, "start_actor_flow": {"x": "1730.4", "y": "5000.4", "z": "368.2"}}
    seed: 3090
  - id: "3093"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 19
    length_m: 81.7
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "-165.6", "y": "5319.0", "z": "372.2"}, "flow_speed": "11", "source_dist_interval": {"from": "14", "to": "30"}, "start_actor_flow": {"x": "-212.4", "y": "5339.1", "z": "372.4"}}
    seed: 3093
  - id: "3099"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 25
    length_m: 80.4
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "271.4", "y": "3924.2", "z": "365.4"}, "flow_speed": "12", "source_dist_interval": {"from": "5", "to": "26"}, "start_actor_flow": {"x": "228.8", "y": "3924.4", "z": "365.6"}}
    seed: 3099
  - id: "3100"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 0
    length_m: 76.0
    turn_deg: 90.0
    trigger_at_m: 8.0
    params: {"end_actor_flow": {"x": "223.8", "y": "3910.2", "z": "365.7"}, "flow_speed": "12", "source_dist_interval": {"from": "12", "to": "25"}, "start_actor_flow": {"x": "266.4", "y": "3910.0", "z": "365.4"}}
    seed: 3100
  - id: "3144"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 18
    length_m: 50.7
    turn_deg: -90.0
    trigger_at_m: 3.9
    params: {}
    seed: 3144
  - id: "3178"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 0
    length_m: 57.9
    turn_deg: -87.0
    trigger_at_m: 4.0
    params: {}
    seed: 3178
  - id: "3184"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 6
    length_m: 58.2
    turn_deg: 87.0
    trigger_at_m: 4.0
    params: {}
    seed: 3184
  - id: "3189"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 11
    length_m: 56.7
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 3189
  - id: "3248"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 19
    length_m: 134.0
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"crossing_angle": "10", "direction": "right", "distance": "41"}
    seed: 3248
  - id: "3255"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 0
    length_m: 118.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"crossing_angle": "0", "direction": "right", "distance": "41"}
    seed: 3255
  - id: "3307"
    scenario_type: Accident
    town: Town13
    weather_id: 0
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 9.9
    params: {"direction": "right", "distance": "41", "speed": "55"}
    seed: 3307
  - id: "3364"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 5
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "27"}
    seed: 3364
  - id: "3373"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 14
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "27"}
    seed: 3373
  - id: "3378"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 19
    length_m: 104.0
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"distance": "26"}
    seed: 3378
  - id: "3380"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 21
    length_m: 104.5
    turn_deg: 3.0
    trigger_at_m: 10.1
    params: {"distance": "26"}
    seed: 3380
  - id: "3410"
    scenario_type: AccidentTwoWays
    town: Town13
    weather_id: 25
    length_m: 133.4
    turn_deg: -24.0
    trigger_at_m: 14.0
    params: {"distance": "44", "frequency": {"from": "60", "to": "130"}}
    seed: 3410
  - id: "3436"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town13
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"bicycle_drive_distance": "116", "bicycle_speed": "9", "distance": "44", "frequency": "85"}
    seed: 3436
  - id: "3457"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 20
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"distance": "40", "frequency": {"from": "56", "to": "137"}}
    seed: 3457
  - id: "3464"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 1
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"distance": "37", "frequency": {"from": "36", "to": "89"}}
    seed: 3464
  - id: "3472"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 9
    length_m: 134.0
    turn_deg: -4.0
    trigger_at_m: 14.0
    params: {"distance": "59", "frequency": {"from": "40", "to": "93"}}
    seed: 3472
  - id: "3476"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 13
    length_m: 134.1
    turn_deg: -1.0
    trigger_at_m: 10.0
    params: {"distance": "57", "frequency": {"from": "32", "to": "97"}}
    seed: 3476
  - id: "3482"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 19
    length_m: 131.6
    turn_deg: -26.0
    trigger_at_m: 10.0
    params: {"distance": "39", "frequency": {"from": "31", "to": "98"}}
    seed: 3482
  - id: "3514"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 25
    length_m: 134.0
    turn_deg: 1.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "9", "direction": "right", "front_vehicle_distance": "9"}
    seed: 3514
  - id: "3520"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 5
    length_m: 134.0
    turn_deg: -1.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "9", "direction": "right", "front_vehicle_distance": "9"}
    seed: 3520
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
  - id: "3564"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 23
    length_m: 104.0
    turn_deg: -1.0
    trigger_at_m: 12.0
    params: {"distance": "53", "offset": "0.26"}
    seed: 3564
  - id: "3572"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 5
    length_m: 102.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"distance": "50", "offset": "0.22"}
    seed: 3572
  - id: "3575"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 8
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 14.1
    params: {"distance": "51", "offset": "0.18"}
    seed: 3575
  - id: "3666"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 21
    length_m: 71.2
    turn_deg: -89.0
    trigger_at_m: 5.9
    params: {"flow_speed": "9", "source_dist_interval": {"from": "20", "to": "29"}}
    seed: 3666
  - id: "3670"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 25
    length_m: 68.6
    turn_deg: -95.0
    trigger_at_m: 0.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "21", "to": "25"}}
    seed: 3670
  - id: "3676"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 5
    length_m: 69.4
    turn_deg: -89.0
    trigger_at_m: 6.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "16", "to": "30"}}
    seed: 3676
  - id: "3697"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 0
    length_m: 72.9
    turn_deg: -91.0
    trigger_at_m: 8.0
    params: {"direction": "left"}
    seed: 3697
  - id: "3708"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 11
    length_m: 63.3
    turn_deg: -90.0
    trigger_at_m: 2.0
    params: {}
    seed: 3708
  - id: "3712"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 15
    length_m: 75.3
    turn_deg: 91.0
    trigger_at_m: 8.0
    params: {}
    seed: 3712
  - id: "3717"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 20
    length_m: 72.1
    turn_deg: 77.0
    trigger_at_m: 2.0
    params: {}
    seed: 3717
  - id: "3731"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 8
    length_m: 75.2
    turn_deg: 91.0
    trigger_at_m: 4.0
    params: {}
    seed: 3731
  - id: "3737"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 14
    length_m: 69.7
    turn_deg: -76.0
    trigger_at_m: 4.0
    params: {}
    seed: 3737
  - id: "3749"
    scenario_type: EnterActorFlow
    town: Town13
    weather_id: 0
    length_m: 82.0
    turn_deg: 0.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "6751.9", "y": "4356.7", "z": "176.3"}, "flow_speed": "19", "source_dist_interval": {"from": "23", "to": "36"}, "start_actor_flow": {"x": "6777.1", "y": "4336.6", "z": "176.5"}}
    seed: 3749
  - id: "3785"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 10
    length_m: 222.3
    turn_deg: -26.0
    trigger_at_m: 2.0
    params: {"end_actor_flow": {"x": "2960.5", "y": "6072.6", "z": "156.2"}, "flow_speed": "9", "source_dist_interval": {"from": "15", "to": "38"}, "start_actor_flow": {"x": "2731.3", "y": "6048.4", "z": "154.9"}}
    seed: 3785
  - id: "3800"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 25
    length_m: 181.9
    turn_deg: 20.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "-2588.1", "y": "5920.0", "z": "157.4"}, "flow_speed": "10", "source_dist_interval": {"from": "15", "to": "42"}, "start_actor_flow": {"x": "-2402.6", "y": "5906.6", "z": "155.5"}}
    seed: 3800
  - id: "3813"
    scenario_type: HighwayCutIn
    town: Town13
    weather_id: 12
    length_m: 142.0
    turn_deg: 0.0
    trigger_at_m: 8.0
    params: {"end_location": {"x": "-3654.1", "y": "-2851.2", "z": "161.4"}, "other_actor_location": {"x": "-3748.8", "y": "-2838.4", "z": "162.8"}}
    seed: 3813
  - id: "3865"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 12
    length_m: 60.2
    turn_deg: -87.0
    trigger_at_m: 4.0
    params: {}
    seed: 3865
  - id: "3869"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 8
    length_m: 56.8
    turn_deg: 93.0
    trigger_at_m: 4.0
    params: {}
    seed: 3869
  - id: "3876"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 23
    length_m: 51.3
    turn_deg: -90.0
    trigger_at_m: 4.0
    params: {}
    seed: 3876
  - id: "3890"
    scenario_type: VanillaNonSignalizedTurn
    town: Town13
    weather_id: 11
    length_m: 59.1
    turn_deg: -90.0
    trigger_at_m: 4.0
    params: {}
    seed: 3890
  - id: "3904"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 25
    length_m: 55.2
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 3904
  - id: "3905"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 0
    length_m: 60.4
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 3905
  - id: "3936"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 13
    length_m: 77.8
    turn_deg: 90.0
    trigger_at_m: 10.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "15", "to": "25"}}
    seed: 3936
  - id: "4183"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 0
    length_m: 68.4
    turn_deg: 91.0
    trigger_at_m: 2.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "15", "to": "28"}}
    seed: 4183
  - id: "4468"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 25
    length_m: 74.5
    turn_deg: 91.0
    trigger_at_m: 8.0
    params: {"flow_speed": "11", "source_dist_interval": {"from": "24", "to": "28"}}
    seed: 4468
  - id: "4669"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 18
    length_m: 73.3
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "20", "to": "27"}}
    seed: 4669
  - id: "4683"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 6
    length_m: 72.7
    turn_deg: 90.0
    trigger_at_m: 2.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "18", "to": "28"}}
    seed: 4683
  - id: "4937"
    scenario_type: SignalizedJunctionRightTurn
    town: Town12
    weather_id: 0
    length_m: 62.3
    turn_deg: -90.0
    trigger_at_m: 0.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "19", "to": "37"}}
    seed: 4937
  - id: "10857"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 18
    length_m: 72.6
    turn_deg: 90.0
    trigger_at_m: 8.0
    params: {}
    seed: 10857
  - id: "11381"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 22
    length_m: 72.6
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {}
    seed: 11381
  - id: "11715"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 18
    length_m: 86.2
    turn_deg: -1.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "-1639.1", "y": "4890.0", "z": "377.0"}, "flow_speed": "13", "source_dist_interval": {"from": "17", "to": "39"}, "start_actor_flow": {"x": "-1662.2", "y": "4908.0", "z": "377.0"}}
    seed: 11715
  - id: "11755"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 6
    length_m: 82.1
    turn_deg: 0.0
    trigger_at_m: 6.0
    params: {"end_actor_flow": {"x": "3281.1", "y": "5750.0", "z": "368.7"}, "flow_speed": "14", "source_dist_interval": {"from": "26", "to": "30"}, "start_actor_flow": {"x": "3267.5", "y": "5724.3", "z": "368.8"}}
    seed: 11755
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
  - id: "14862"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 19
    length_m: 57.2
    turn_deg: 93.0
    trigger_at_m: 4.0
    params: {}
    seed: 14862
  - id: "14909"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 14
    length_m: 55.8
    turn_deg: 90.0
    trigger_at_m: 4.1
    params: {}
    seed: 14909
  - id: "17563"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 12
    length_m: 117.2
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 17563
  - id: "17569"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 18
    length_m: 117.1
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 17569
  - id: "17598"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 21
    length_m: 122.3
    turn_deg: 2.0
    trigger_at_m: 0.0
    params: {}
    seed: 17598
  - id: "17635"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 6
    length_m: 117.4
    turn_deg: 1.0
    trigger_at_m: 0.0
    params: {}
    seed: 17635
  - id: "17655"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 0
    length_m: 122.3
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 17655
  - id: "17752"
    scenario_type: DynamicObjectCrossing
    town: Town12
    weather_id: 19
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "11", "direction": "right", "distance": "42"}
    seed: 17752
  - id: "18252"
    scenario_type: ParkingCrossingPedestrian
    town: Town12
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 10.0
    params: {"crossing_angle": "2", "direction": "right", "distance": "36"}
    seed: 18252
  - id: "18305"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 0
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"direction": "right"}
    seed: 18305
  - id: "18311"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 6
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"direction": "right"}
    seed: 18311
  - id: "18356"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 25
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"direction": "right"}
    seed: 18356
  - id: "20920"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 15
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"distance": "40", "frequency": {"from": "61", "to": "183"}}
    seed: 20920
  - id: "23658"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 2
    length_m: 105.6
    turn_deg: -65.0
    trigger_at_m: 0.0
    params: {"end_actor_flow": {"x": "-819.5", "y": "4735.0", "z": "369.4"}, "flow_speed": "14", "source_dist_interval": {"from": "17", "to": "36"}, "start_actor_flow": {"x": "-819.3", "y": "4851.7", "z": "372.8"}}
    seed: 23658
  - id: "23659"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 3
    length_m: 100.1
    turn_deg: -10.0
    trigger_at_m: 4.3
    params: {"end_actor_flow": {"x": "2643.4", "y": "3147.4", "z": "366.0"}, "flow_speed": "10", "source_dist_interval": {"from": "20", "to": "40"}, "start_actor_flow": {"x": "2560.4", "y": "3212.2", "z": "366.0"}}
    seed: 23659
  - id: "23670"
    scenario_type: HighwayExit
    town: Town13
    weather_id: 15
    length_m: 165.6
    turn_deg: 14.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "496.5", "y": "5996.2", "z": "165.5"}, "flow_speed": "13", "source_dist_interval": {"from": "16", "to": "33"}, "start_actor_flow": {"x": "669.6", "y": "6004.2", "z": "164.7"}}
    seed: 23670
  - id: "23687"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 9
    length_m: 154.3
    turn_deg: -32.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "-2469.2", "y": "4109.8", "z": "363.4"}, "flow_speed": "13", "source_dist_interval": {"from": "11", "to": "46"}, "start_actor_flow": {"x": "-2500.7", "y": "4266.9", "z": "365.4"}}
    seed: 23687
  - id: "23695"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 19
    length_m: 154.2
    turn_deg: -25.0
    trigger_at_m: 8.0
    params: {"direction": "right", "end_actor_flow": {"x": "-3653.7", "y": "-2851.2", "z": "161.4"}, "flow_speed": "17", "source_dist_interval": {"from": "42", "to": "84"}, "start_actor_flow": {"x": "-3799.9", "y": "-2851.2", "z": "163.5"}}
    seed: 23695
  - id: "23700"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 25
    length_m: 113.1
    turn_deg: -65.0
    trigger_at_m: 6.0
    params: {"direction": "right", "end_actor_flow": {"x": "-819.6", "y": "4647.0", "z": "368.7"}, "flow_speed": "18", "source_dist_interval": {"from": "36", "to": "94"}, "start_actor_flow": {"x": "-819.4", "y": "4761.3", "z": "370.1"}}
    seed: 23700
  - id: "23708"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 7
    length_m: 148.3
    turn_deg: -28.0
    trigger_at_m: 6.0
    params: {"direction": "right", "end_actor_flow": {"x": "612.3", "y": "3078.8", "z": "361.8"}, "flow_speed": "16", "source_dist_interval": {"from": "42", "to": "91"}, "start_actor_flow": {"x": "754.6", "y": "3078.7", "z": "361.8"}}
    seed: 23708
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
  - id: "23910"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 1
    length_m: 106.3
    turn_deg: 43.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "4031.8", "y": "4060.2", "z": "368.7"}, "flow_speed": "16", "source_dist_interval": {"from": "49", "to": "86"}, "start_actor_flow": {"x": "4049.6", "y": "3948.6", "z": "369.5"}}
    seed: 23910
  - id: "23918"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 10
    length_m: 133.9
    turn_deg: 16.0
    trigger_at_m: 8.0
    params: {"end_actor_flow": {"x": "-5744.8", "y": "4305.1", "z": "179.7"}, "flow_speed": "16", "source_dist_interval": {"from": "42", "to": "98"}, "start_actor_flow": {"x": "-5747.5", "y": "4445.2", "z": "182.4"}}
    seed: 23918
  - id: "23930"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 25
    length_m: 111.9
    turn_deg: 37.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "3901.7", "y": "4878.8", "z": "367.1"}, "flow_speed": "15", "source_dist_interval": {"from": "46", "to": "82"}, "start_actor_flow": {"x": "3910.6", "y": "4768.5", "z": "367.8"}}
    seed: 23930
  - id: "24041"
    scenario_type: HighwayExit
    town: Town13
    weather_id: 20
    length_m: 161.4
    turn_deg: 20.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "-2590.6", "y": "5905.5", "z": "157.4"}, "flow_speed": "15", "source_dist_interval": {"from": "20", "to": "40"}, "start_actor_flow": {"x": "-2425.4", "y": "5906.5", "z": "155.7"}}
    seed: 24041
  - id: "24071"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 1
    length_m: 154.2
    turn_deg: -25.0
    trigger_at_m: 8.0
    params: {"direction": "right", "end_actor_flow": {"x": "-3653.7", "y": "-2851.2", "z": "161.4"}, "flow_speed": "17", "source_dist_interval": {"from": "42", "to": "84"}, "start_actor_flow": {"x": "-3799.9", "y": "-2851.2", "z": "163.5"}}
    seed: 24071
  - id: "24078"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 9
    length_m: 113.1
    turn_deg: -65.0
    trigger_at_m: 6.0
    params: {"direction": "right", "end_actor_flow": {"x": "-819.6", "y": "4647.0", "z": "368.7"}, "flow_speed": "18", "source_dist_interval": {"from": "36", "to": "94"}, "start_actor_flow": {"x": "-819.4", "y": "4761.3", "z": "370.1"}}
    seed: 24078
  - id: "24092"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town13
    weather_id: 26
    length_m: 151.1
    turn_deg: 1.0
    trigger_at_m: 2.0
    params: {"end_actor_flow": {"x": "-5741.8", "y": "4688.3", "z": "186.4"}, "flow_speed": "10", "source_dist_interval": {"from": "12", "to": "30"}, "start_actor_flow": {"x": "-5719.0", "y": "4852.1", "z": "187.6"}}
    seed: 24092
  - id: "24098"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 6
    length_m: 106.3
    turn_deg: 43.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "4031.8", "y": "4060.2", "z": "368.7"}, "flow_speed": "16", "source_dist_interval": {"from": "49", "to": "86"}, "start_actor_flow": {"x": "4049.6", "y": "3948.6", "z": "369.5"}}
    seed: 24098
  - id: "24206"
    scenario_type: ParkingCrossingPedestrian
    town: Town03
    weather_id: 10
    length_m: 134.0
    turn_deg: 58.0
    trigger_at_m: 10.5
    params: {"crossing_angle": "6", "direction": "right", "distance": "45"}
    seed: 24206
  - id: "24211"
    scenario_type: DynamicObjectCrossing
    town: Town01
    weather_id: 15
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"blocker_model": "static.prop.container", "crossing_angle": "8", "direction": "right", "distance": "44"}
    seed: 24211
  - id: "24224"
    scenario_type: DynamicObjectCrossing
    town: Town02
    weather_id: 5
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "0", "direction": "right", "distance": "40"}
    seed: 24224
  - id: "24240"
    scenario_type: Accident
    town: Town10HD
    weather_id: 23
    length_m: 102.3
    turn_deg: 89.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "42", "speed": "53"}
    seed: 24240
  - id: "24252"
    scenario_type: DynamicObjectCrossing
    town: Town11
    weather_id: 10
    length_m: 134.5
    turn_deg: 14.0
    trigger_at_m: 12.0
    params: {"blocker_model": "static.prop.container", "crossing_angle": "4", "direction": "right", "distance": "50"}
    seed: 24252
  - id: "24258"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town07
    weather_id: 18
    length_m: 132.5
    turn_deg: -51.0
    trigger_at_m: 11.7
    params: {"bicycle_drive_distance": "80", "bicycle_speed": "7", "distance": "41", "frequency": "75"}
    seed: 24258
  - id: "24294"
    scenario_type: ParkingCrossingPedestrian
    town: Town02
    weather_id: 6
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"crossing_angle": "12", "direction": "right", "distance": "40"}
    seed: 24294
  - id: "24330"
    scenario_type: HardBreakRoute
    town: Town10HD
    weather_id: 21
    length_m: 102.3
    turn_deg: 89.0
    trigger_at_m: 14.0
    params: {}
    seed: 24330
  - id: "24333"
    scenario_type: DynamicObjectCrossing
    town: Town15
    weather_id: 25
    length_m: 133.8
    turn_deg: -7.0
    trigger_at_m: 10.1
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "3", "direction": "right", "distance": "43"}
    seed: 24333
  - id: "24340"
    scenario_type: ControlLoss
    town: Town10HD
    weather_id: 6
    length_m: 102.3
    turn_deg: 89.0
    trigger_at_m: 10.0
    params: {}
    seed: 24340
  - id: "24367"
    scenario_type: ConstructionObstacle
    town: Town06
    weather_id: 10
    length_m: 134.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"direction": "right", "distance": "40", "speed": "47"}
    seed: 24367
  - id: "24757"
    scenario_type: ParkedObstacle
    town: Town06
    weather_id: 9
    length_m: 134.1
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "43", "speed": "41"}
    seed: 24757
  - id: "24759"
    scenario_type: ParkingCutIn
    town: Town05
    weather_id: 11
    length_m: 136.8
    turn_deg: 89.0
    trigger_at_m: 12.1
    params: {"direction": "right"}
    seed: 24759
  - id: "24781"
    scenario_type: HardBreakRoute
    town: Town01
    weather_id: 10
    length_m: 130.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {}
    seed: 24781
  - id: "24784"
    scenario_type: ControlLoss
    town: Town02
    weather_id: 13
    length_m: 104.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {}
    seed: 24784
  - id: "24785"
    scenario_type: ConstructionObstacle
    town: Town04
    weather_id: 14
    length_m: 146.0
    turn_deg: 41.0
    trigger_at_m: 13.1
    params: {"direction": "right", "distance": "41", "speed": "53"}
    seed: 24785
  - id: "24795"
    scenario_type: ConstructionObstacle
    town: Town04
    weather_id: 0
    length_m: 142.5
    turn_deg: 29.0
    trigger_at_m: 11.2
    params: {"direction": "right", "distance": "41", "speed": "47"}
    seed: 24795
  - id: "24816"
    scenario_type: Accident
    town: Town03
    weather_id: 25
    length_m: 126.2
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "44", "speed": "55"}
    seed: 24816
  - id: "24841"
    scenario_type: ControlLoss
    town: Town01
    weather_id: 0
    length_m: 132.0
    turn_deg: 0.0
    trigger_at_m: 12.0
    params: {}
    seed: 24841
  - id: "25300"
    scenario_type: HazardAtSideLane
    town: Town04
    weather_id: 26
    length_m: 155.5
    turn_deg: 76.0
    trigger_at_m: 17.5
    params: {"bicycle_drive_distance": "59", "bicycle_speed": "12", "distance": "45", "speed": "33"}
    seed: 25300
  - id: "25318"
    scenario_type: ParkedObstacle
    town: Town05
    weather_id: 20
    length_m: 143.2
    turn_deg: 57.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "40", "speed": "40"}
    seed: 25318
  - id: "25358"
    scenario_type: StaticCutIn
    town: Town06
    weather_id: 12
    length_m: 139.3
    turn_deg: -166.0
    trigger_at_m: 12.1
    params: {"direction": "right", "distance": "40"}
    seed: 25358
  - id: "25378"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 9
    length_m: 96.2
    turn_deg: -1.0
    trigger_at_m: 10.0
    params: {"distance": "30"}
    seed: 25378
  - id: "25381"
    scenario_type: HazardAtSideLane
    town: Town05
    weather_id: 12
    length_m: 135.0
    turn_deg: 4.0
    trigger_at_m: 10.0
    params: {"bicycle_drive_distance": "73", "bicycle_speed": "8", "distance": "41", "speed": "54"}
    seed: 25381
  - id: "25383"
    scenario_type: ParkedObstacle
    town: Town15
    weather_id: 14
    length_m: 139.7
    turn_deg: 59.0
    trigger_at_m: 12.3
    params: {"direction": "right", "distance": "40", "speed": "56"}
    seed: 25383
  - id: "25424"
    scenario_type: ConstructionObstacleTwoWays
    town: Town11
    weather_id: 9
    length_m: 108.0
    turn_deg: -1.0
    trigger_at_m: 14.0
    params: {"distance": "45", "frequency": {"from": "43", "to": "191"}}
    seed: 25424
  - id: "25439"
    scenario_type: HazardAtSideLane
    town: Town15
    weather_id: 0
    length_m: 129.4
    turn_deg: -47.0
    trigger_at_m: 14.0
    params: {"bicycle_drive_distance": "40", "bicycle_speed": "8", "distance": "44", "speed": "32"}
    seed: 25439
  - id: "25845"
    scenario_type: AccidentTwoWays
    town: Town15
    weather_id: 18
    length_m: 106.0
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"distance": "40", "frequency": {"from": "36", "to": "178"}}
    seed: 25845
  - id: "25854"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town03
    weather_id: 1
    length_m: 132.4
    turn_deg: -51.0
    trigger_at_m: 11.5
    params: {"bicycle_drive_distance": "96", "bicycle_speed": "10", "distance": "45", "frequency": "90"}
    seed: 25854
  - id: "25857"
    scenario_type: AccidentTwoWays
    town: Town05
    weather_id: 5
    length_m: 131.4
    turn_deg: -85.0
    trigger_at_m: 9.9
    params: {"distance": "44", "frequency": {"from": "62", "to": "109"}}
    seed: 25857
  - id: "25863"
    scenario_type: PedestrianCrossing
    town: Town07
    weather_id: 11
    length_m: 86.0
    turn_deg: 1.0
    trigger_at_m: 4.0
    params: {}
    seed: 25863
  - id: "25865"
    scenario_type: ParkedObstacleTwoWays
    town: Town11
    weather_id: 13
    length_m: 102.2
    turn_deg: 4.0
    trigger_at_m: 14.0
    params: {"distance": "42", "frequency": {"from": "46", "to": "106"}}
    seed: 25865
  - id: "25896"
    scenario_type: ParkedObstacleTwoWays
    town: Town03
    weather_id: 23
    length_m: 132.4
    turn_deg: -51.0
    trigger_at_m: 13.4
    params: {"distance": "44", "frequency": {"from": "38", "to": "119"}}
    seed: 25896
  - id: "25928"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town11
    weather_id: 7
    length_m: 102.0
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"distance": "49", "frequency": {"from": "30", "to": "90"}}
    seed: 25928
  - id: "25951"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town04
    weather_id: 7
    length_m: 136.3
    turn_deg: 71.0
    trigger_at_m: 12.2
    params: {"bicycle_drive_distance": "110", "bicycle_speed": "8", "distance": "42", "frequency": "100"}
    seed: 25951
  - id: "25955"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town05
    weather_id: 11
    length_m: 136.5
    turn_deg: 79.0
    trigger_at_m: 10.0
    params: {"bicycle_drive_distance": "93", "bicycle_speed": "11", "distance": "44", "frequency": "82"}
    seed: 25955
  - id: "25968"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 0
    length_m: 50.8
    turn_deg: -93.0
    trigger_at_m: 4.0
    params: {}
    seed: 25968
  - id: "25975"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 8
    length_m: 48.8
    turn_deg: -87.0
    trigger_at_m: 4.0
    params: {}
    seed: 25975
  - id: "26393"
    scenario_type: ParkingExit
    town: Town03
    weather_id: 12
    length_m: 136.4
    turn_deg: 69.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "9", "direction": "right", "front_vehicle_distance": "9"}
    seed: 26393
  - id: "26394"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 13
    length_m: 137.0
    turn_deg: 0.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "424.8", "y": "-10.5", "z": "0.0"}, "flow_speed": "10", "source_dist_interval": {"from": "14", "to": "30"}, "start_actor_flow": {"x": "495.7", "y": "36.5", "z": "0.0"}}
    seed: 26394
  - id: "26396"
    scenario_type: StaticCutIn
    town: Town05
    weather_id: 15
    length_m: 135.8
    turn_deg: 56.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "41"}
    seed: 26396
  - id: "26401"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 22
    length_m: 124.4
    turn_deg: 0.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "-171.9", "y": "149.2", "z": "0.0"}, "flow_speed": "10", "source_dist_interval": {"from": "11", "to": "33"}, "start_actor_flow": {"x": "-74.2", "y": "205.1", "z": "0.0"}}
    seed: 26401
  - id: "26405"
    scenario_type: StaticCutIn
    town: Town15
    weather_id: 0
    length_m: 135.6
    turn_deg: 46.0
    trigger_at_m: 14.2
    params: {"direction": "right", "distance": "45"}
    seed: 26405
  - id: "26406"
    scenario_type: HardBreakRoute
    town: Town04
    weather_id: 1
    length_m: 146.0
    turn_deg: 41.0
    trigger_at_m: 13.1
    params: {}
    seed: 26406
  - id: "26408"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 3
    length_m: 139.0
    turn_deg: 0.0
    trigger_at_m: 6.1
    params: {"end_actor_flow": {"x": "424.8", "y": "-10.5", "z": "0.0"}, "flow_speed": "10", "source_dist_interval": {"from": "14", "to": "34"}, "start_actor_flow": {"x": "495.7", "y": "36.5", "z": "0.0"}}
    seed: 26408
  - id: "26418"
    scenario_type: ControlLoss
    town: Town11
    weather_id: 14
    length_m: 134.0
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {}
    seed: 26418
  - id: "26435"
    scenario_type: ParkingExit
    town: Town03
    weather_id: 8
    length_m: 132.4
    turn_deg: -51.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "9", "direction": "right", "front_vehicle_distance": "9"}
    seed: 26435
  - id: "26456"
    scenario_type: HardBreakRoute
    town: Town03
    weather_id: 6
    length_m: 132.4
    turn_deg: -51.0
    trigger_at_m: 13.4
    params: {}
    seed: 26456
  - id: "26458"
    scenario_type: T_Junction
    town: Town07
    weather_id: 8
    length_m: 72.6
    turn_deg: 89.0
    trigger_at_m: 22.0
    params: {}
    seed: 26458
  - id: "26944"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town04
    weather_id: 11
    length_m: 87.9
    turn_deg: 1.0
    trigger_at_m: 10.0
    params: {"direction": "right"}
    seed: 26944
  - id: "26950"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town03
    weather_id: 19
    length_m: 73.0
    turn_deg: -89.0
    trigger_at_m: 6.0
    params: {"direction": "right"}
    seed: 26950
  - id: "26956"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 26
    length_m: 70.1
    turn_deg: -88.0
    trigger_at_m: 10.0
    params: {"flow_speed": "12", "source_dist_interval": {"from": "22", "to": "38"}}
    seed: 26956
  - id: "26966"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 10
    length_m: 74.0
    turn_deg: -91.0
    trigger_at_m: 8.0
    params: {"flow_speed": "14", "source_dist_interval": {"from": "23", "to": "31"}}
    seed: 26966
  - id: "26990"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town03
    weather_id: 11
    length_m: 79.5
    turn_deg: 91.0
    trigger_at_m: 4.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "22", "to": "30"}}
    seed: 26990
  - id: "27018"
    scenario_type: SignalizedJunctionRightTurn
    town: Town15
    weather_id: 18
    length_m: 74.4
    turn_deg: -87.0
    trigger_at_m: 9.9
    params: {"flow_speed": "13", "source_dist_interval": {"from": "22", "to": "26"}}
    seed: 27018
  - id: "27494"
    scenario_type: BlockedIntersection
    town: Town04
    weather_id: 9
    length_m: 81.9
    turn_deg: 62.0
    trigger_at_m: 9.7
    params: {}
    seed: 27494
  - id: "27506"
    scenario_type: EnterActorFlow
    town: Town05
    weather_id: 23
    length_m: 74.6
    turn_deg: -91.0
    trigger_at_m: 4.0
    params: {"end_actor_flow": {"x": "-19.6", "y": "-84.4", "z": "0.0"}, "flow_speed": "12", "source_dist_interval": {"from": "25", "to": "33"}, "start_actor_flow": {"x": "-76.8", "y": "-84.5", "z": "0.0"}}
    seed: 27506
  - id: "27515"
    scenario_type: PedestrianCrossing
    town: Town03
    weather_id: 7
    length_m: 76.5
    turn_deg: -110.0
    trigger_at_m: 8.2
    params: {}
    seed: 27515
  - id: "27529"
    scenario_type: PedestrianCrossing
    town: Town04
    weather_id: 23
    length_m: 66.5
    turn_deg: -91.0
    trigger_at_m: 4.0
    params: {}
    seed: 27529
  - id: "27532"
    scenario_type: BlockedIntersection
    town: Town11
    weather_id: 0
    length_m: 67.3
    turn_deg: -86.0
    trigger_at_m: 4.1
    params: {}
    seed: 27532
  - id: "27582"
    scenario_type: PedestrianCrossing
    town: Town11
    weather_id: 5
    length_m: 65.1
    turn_deg: -87.0
    trigger_at_m: 6.0
    params: {}
    seed: 27582
  - id: "28035"
    scenario_type: T_Junction
    town: Town01
    weather_id: 1
    length_m: 112.9
    turn_deg: -90.0
    trigger_at_m: 20.0
    params: {}
    seed: 28035
  - id: "28048"
    scenario_type: T_Junction
    town: Town02
    weather_id: 15
    length_m: 77.9
    turn_deg: 90.0
    trigger_at_m: 22.0
    params: {}
    seed: 28048
  - id: "28087"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 8
    length_m: 75.2
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "19", "to": "26"}}
    seed: 28087
  - id: "28093"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 14
    length_m: 77.5
    turn_deg: 90.0
    trigger_at_m: 8.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "16", "to": "27"}}
    seed: 28093
  - id: "28099"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 22
    length_m: 80.4
    turn_deg: 93.0
    trigger_at_m: 6.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "24", "to": "28"}}
    seed: 28099
  - id: "28111"
    scenario_type: T_Junction
    town: Town04
    weather_id: 9
    length_m: 86.6
    turn_deg: -39.0
    trigger_at_m: 26.0
    params: {}
    seed: 28111
  - id: "28154"
    scenario_type: T_Junction
    town: Town10HD
    weather_id: 6
    length_m: 154.9
    turn_deg: -55.0
    trigger_at_m: 22.0
    params: {}
    seed: 28154
  - id: "28198"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town15
    weather_id: 3
    length_m: 77.9
    turn_deg: 113.0
    trigger_at_m: 4.1
    params: {"flow_speed": "10", "source_dist_interval": {"from": "16", "to": "25"}}
    seed: 28198
  - id: "28210"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 18
    length_m: 76.8
    turn_deg: 89.0
    trigger_at_m: 4.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "16", "to": "30"}}
    seed: 28210
  - id: "28219"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 1
    length_m: 76.7
    turn_deg: 91.0
    trigger_at_m: 8.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "17", "to": "27"}}
    seed: 28219
  - id: "28229"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 12
    length_m: 82.9
    turn_deg: 88.0
    trigger_at_m: 4.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "15", "to": "26"}}
    seed: 28229
  - id: "28241"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 0
    length_m: 73.2
    turn_deg: 90.0
    trigger_at_m: 6.0
    params: {"flow_speed": "8", "source_dist_interval": {"from": "21", "to": "27"}}
    seed: 28241
  - id: "28243"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 2
    length_m: 78.4
    turn_deg: 90.0
    trigger_at_m: 8.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "23", "to": "30"}}
    seed: 28243
  - id: "28330"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 6
    length_m: 82.2
    turn_deg: 94.0
    trigger_at_m: 6.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "22", "to": "25"}}
    seed: 28330
