name: bench220-towns
description: >
  The 55 Bench2Drive-220 routes in the CARLA towns whose maps are public
  (Town01, Town02, Town03, Town04, Town05, Town06, Town07, Town10HD), in file order: run them on their towns' own roads
  with --roads carla, or on the templates as every other set (docs/roads.md).
routes:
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
  - id: "25896"
    scenario_type: ParkedObstacleTwoWays
    town: Town03
    weather_id: 23
    length_m: 132.4
    turn_deg: -51.0
    trigger_at_m: 13.4
    params: {"distance": "44", "frequency": {"from": "38", "to": "119"}}
    seed: 25896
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
