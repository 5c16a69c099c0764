name: train-twins
description: >
  Twins of evaluation routes, for comparison only: 5 per scenario type, each an
  evaluation route with its numbers scaled by up to 20 %. A model trained on these is tested on
  near-copies of its training routes.
routes:
  - id: "twin_Accident_0"
    scenario_type: Accident
    town: Town12
    weather_id: 17
    length_m: 133.2
    turn_deg: 1.0
    trigger_at_m: 9.5
    params: {"direction": "right", "distance": "35", "speed": "60"}
    seed: 900000
  - id: "twin_Accident_1"
    scenario_type: Accident
    town: Town12
    weather_id: 9
    length_m: 125.7
    turn_deg: 3.0
    trigger_at_m: 15.1
    params: {"direction": "right", "distance": "48", "speed": "65"}
    seed: 900001
  - id: "twin_Accident_2"
    scenario_type: Accident
    town: Town13
    weather_id: 16
    length_m: 145.3
    turn_deg: 0.0
    trigger_at_m: 10.4
    params: {"direction": "right", "distance": "38", "speed": "65"}
    seed: 900002
  - id: "twin_Accident_3"
    scenario_type: Accident
    town: Town10HD
    weather_id: 20
    length_m: 101.2
    turn_deg: 89.0
    trigger_at_m: 11.2
    params: {"direction": "right", "distance": "42", "speed": "60"}
    seed: 900003
  - id: "twin_Accident_4"
    scenario_type: Accident
    town: Town03
    weather_id: 7
    length_m: 126.9
    turn_deg: 0.0
    trigger_at_m: 11.7
    params: {"direction": "right", "distance": "40", "speed": "49"}
    seed: 900004
  - id: "twin_AccidentTwoWays_0"
    scenario_type: AccidentTwoWays
    town: Town12
    weather_id: 17
    length_m: 125.8
    turn_deg: 1.0
    trigger_at_m: 12.5
    params: {"distance": "35", "frequency": {"from": "31", "to": "174"}}
    seed: 900005
  - id: "twin_AccidentTwoWays_1"
    scenario_type: AccidentTwoWays
    town: Town12
    weather_id: 14
    length_m: 111.8
    turn_deg: 0.0
    trigger_at_m: 11.2
    params: {"distance": "42", "frequency": {"from": "58", "to": "105"}}
    seed: 900006
  - id: "twin_AccidentTwoWays_2"
    scenario_type: AccidentTwoWays
    town: Town13
    weather_id: 16
    length_m: 131.6
    turn_deg: -24.0
    trigger_at_m: 16.2
    params: {"distance": "41", "frequency": {"from": "71", "to": "133"}}
    seed: 900007
  - id: "twin_AccidentTwoWays_3"
    scenario_type: AccidentTwoWays
    town: Town15
    weather_id: 11
    length_m: 100.9
    turn_deg: 1.0
    trigger_at_m: 10.8
    params: {"distance": "37", "frequency": {"from": "39", "to": "165"}}
    seed: 900008
  - id: "twin_AccidentTwoWays_4"
    scenario_type: AccidentTwoWays
    town: Town05
    weather_id: 6
    length_m: 137.5
    turn_deg: -85.0
    trigger_at_m: 10.1
    params: {"distance": "44", "frequency": {"from": "64", "to": "95"}}
    seed: 900009
  - id: "twin_BlockedIntersection_0"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 9
    length_m: 71.5
    turn_deg: -61.0
    trigger_at_m: 3.8
    params: {}
    seed: 900010
  - id: "twin_BlockedIntersection_1"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 11
    length_m: 69.2
    turn_deg: -90.0
    trigger_at_m: 3.9
    params: {}
    seed: 900011
  - id: "twin_BlockedIntersection_2"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 25
    length_m: 73.6
    turn_deg: -89.0
    trigger_at_m: 8.2
    params: {}
    seed: 900012
  - id: "twin_BlockedIntersection_3"
    scenario_type: BlockedIntersection
    town: Town04
    weather_id: 11
    length_m: 73.7
    turn_deg: 62.0
    trigger_at_m: 10.8
    params: {}
    seed: 900013
  - id: "twin_BlockedIntersection_4"
    scenario_type: BlockedIntersection
    town: Town11
    weather_id: 19
    length_m: 67.6
    turn_deg: -86.0
    trigger_at_m: 3.8
    params: {}
    seed: 900014
  - id: "twin_ConstructionObstacle_0"
    scenario_type: ConstructionObstacle
    town: Town12
    weather_id: 13
    length_m: 148.3
    turn_deg: 6.0
    trigger_at_m: 8.3
    params: {"direction": "right", "distance": "38", "speed": "58"}
    seed: 900015
  - id: "twin_ConstructionObstacle_1"
    scenario_type: ConstructionObstacle
    town: Town12
    weather_id: 16
    length_m: 129.0
    turn_deg: -1.0
    trigger_at_m: 12.3
    params: {"direction": "right", "distance": "42", "speed": "60"}
    seed: 900016
  - id: "twin_ConstructionObstacle_2"
    scenario_type: ConstructionObstacle
    town: Town06
    weather_id: 11
    length_m: 144.4
    turn_deg: 0.0
    trigger_at_m: 14.7
    params: {"direction": "right", "distance": "44", "speed": "56"}
    seed: 900017
  - id: "twin_ConstructionObstacle_3"
    scenario_type: ConstructionObstacle
    town: Town04
    weather_id: 26
    length_m: 132.1
    turn_deg: 41.0
    trigger_at_m: 12.0
    params: {"direction": "right", "distance": "35", "speed": "62"}
    seed: 900018
  - id: "twin_ConstructionObstacle_4"
    scenario_type: ConstructionObstacle
    town: Town04
    weather_id: 7
    length_m: 130.9
    turn_deg: 29.0
    trigger_at_m: 9.0
    params: {"direction": "right", "distance": "44", "speed": "47"}
    seed: 900019
  - id: "twin_ConstructionObstacleTwoWays_0"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 8
    length_m: 135.7
    turn_deg: 0.0
    trigger_at_m: 11.6
    params: {"distance": "45", "frequency": {"from": "70", "to": "155"}}
    seed: 900020
  - id: "twin_ConstructionObstacleTwoWays_1"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 24
    length_m: 137.7
    turn_deg: 0.0
    trigger_at_m: 12.8
    params: {"distance": "39", "frequency": {"from": "78", "to": "144"}}
    seed: 900021
  - id: "twin_ConstructionObstacleTwoWays_2"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 12
    length_m: 136.7
    turn_deg: 0.0
    trigger_at_m: 13.5
    params: {"distance": "46", "frequency": {"from": "56", "to": "179"}}
    seed: 900022
  - id: "twin_ConstructionObstacleTwoWays_3"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 3
    length_m: 122.4
    turn_deg: 0.0
    trigger_at_m: 14.6
    params: {"distance": "42", "frequency": {"from": "59", "to": "202"}}
    seed: 900023
  - id: "twin_ConstructionObstacleTwoWays_4"
    scenario_type: ConstructionObstacleTwoWays
    town: Town11
    weather_id: 15
    length_m: 111.4
    turn_deg: -1.0
    trigger_at_m: 13.1
    params: {"distance": "51", "frequency": {"from": "45", "to": "177"}}
    seed: 900024
  - id: "twin_ControlLoss_0"
    scenario_type: ControlLoss
    town: Town13
    weather_id: 18
    length_m: 123.3
    turn_deg: -31.0
    trigger_at_m: 12.8
    params: {}
    seed: 900025
  - id: "twin_ControlLoss_1"
    scenario_type: ControlLoss
    town: Town10HD
    weather_id: 25
    length_m: 92.7
    turn_deg: 89.0
    trigger_at_m: 8.3
    params: {}
    seed: 900026
  - id: "twin_ControlLoss_2"
    scenario_type: ControlLoss
    town: Town02
    weather_id: 14
    length_m: 98.4
    turn_deg: 0.0
    trigger_at_m: 14.1
    params: {}
    seed: 900027
  - id: "twin_ControlLoss_3"
    scenario_type: ControlLoss
    town: Town01
    weather_id: 20
    length_m: 136.2
    turn_deg: 0.0
    trigger_at_m: 13.8
    params: {}
    seed: 900028
  - id: "twin_ControlLoss_4"
    scenario_type: ControlLoss
    town: Town11
    weather_id: 9
    length_m: 129.1
    turn_deg: 1.0
    trigger_at_m: 9.3
    params: {}
    seed: 900029
  - id: "twin_CrossingBicycleFlow_0"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 5
    length_m: 78.4
    turn_deg: 90.0
    trigger_at_m: 6.1
    params: {"flow_speed": "7", "source_dist_interval": {"from": "16", "to": "33"}}
    seed: 900030
  - id: "twin_CrossingBicycleFlow_1"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 25
    length_m: 74.5
    turn_deg: 91.0
    trigger_at_m: 8.5
    params: {"flow_speed": "11", "source_dist_interval": {"from": "11", "to": "34"}}
    seed: 900031
  - id: "twin_CrossingBicycleFlow_2"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 14
    length_m: 84.8
    turn_deg: 90.0
    trigger_at_m: 6.3
    params: {"flow_speed": "12", "source_dist_interval": {"from": "16", "to": "28"}}
    seed: 900032
  - id: "twin_CrossingBicycleFlow_3"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 11
    length_m: 75.8
    turn_deg: 90.0
    trigger_at_m: 5.1
    params: {"flow_speed": "10", "source_dist_interval": {"from": "5", "to": "31"}}
    seed: 900033
  - id: "twin_CrossingBicycleFlow_4"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 1
    length_m: 82.3
    turn_deg: 90.0
    trigger_at_m: 7.4
    params: {"flow_speed": "11", "source_dist_interval": {"from": "10", "to": "23"}}
    seed: 900034
  - id: "twin_DynamicObjectCrossing_0"
    scenario_type: DynamicObjectCrossing
    town: Town12
    weather_id: 15
    length_m: 124.0
    turn_deg: 0.0
    trigger_at_m: 13.4
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "10", "direction": "right", "distance": "45"}
    seed: 900035
  - id: "twin_DynamicObjectCrossing_1"
    scenario_type: DynamicObjectCrossing
    town: Town01
    weather_id: 7
    length_m: 140.9
    turn_deg: 0.0
    trigger_at_m: 12.3
    params: {"blocker_model": "static.prop.container", "crossing_angle": "8", "direction": "right", "distance": "38"}
    seed: 900036
  - id: "twin_DynamicObjectCrossing_2"
    scenario_type: DynamicObjectCrossing
    town: Town02
    weather_id: 11
    length_m: 130.4
    turn_deg: 0.0
    trigger_at_m: 9.8
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "1", "direction": "right", "distance": "45"}
    seed: 900037
  - id: "twin_DynamicObjectCrossing_3"
    scenario_type: DynamicObjectCrossing
    town: Town11
    weather_id: 9
    length_m: 124.3
    turn_deg: 14.0
    trigger_at_m: 11.8
    params: {"blocker_model": "static.prop.container", "crossing_angle": "5", "direction": "right", "distance": "41"}
    seed: 900038
  - id: "twin_DynamicObjectCrossing_4"
    scenario_type: DynamicObjectCrossing
    town: Town15
    weather_id: 5
    length_m: 146.1
    turn_deg: -7.0
    trigger_at_m: 11.9
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "3", "direction": "right", "distance": "44"}
    seed: 900039
  - id: "twin_EnterActorFlow_0"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 12
    length_m: 83.4
    turn_deg: 91.0
    trigger_at_m: 5.5
    params: {"flow_speed": "14", "source_dist_interval": {"from": "33", "to": "34"}}
    seed: 900040
  - id: "twin_EnterActorFlow_1"
    scenario_type: EnterActorFlow
    town: Town13
    weather_id: 19
    length_m: 78.3
    turn_deg: 0.0
    trigger_at_m: 6.3
    params: {"flow_speed": "21", "source_dist_interval": {"from": "26", "to": "43"}}
    seed: 900041
  - id: "twin_EnterActorFlow_2"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 26
    length_m: 83.1
    turn_deg: -1.0
    trigger_at_m: 5.2
    params: {"flow_speed": "14", "source_dist_interval": {"from": "14", "to": "42"}}
    seed: 900042
  - id: "twin_EnterActorFlow_3"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 14
    length_m: 82.1
    turn_deg: 0.0
    trigger_at_m: 7.0
    params: {"flow_speed": "14", "source_dist_interval": {"from": "27", "to": "32"}}
    seed: 900043
  - id: "twin_EnterActorFlow_4"
    scenario_type: EnterActorFlow
    town: Town05
    weather_id: 0
    length_m: 78.7
    turn_deg: -91.0
    trigger_at_m: 4.2
    params: {"flow_speed": "10", "source_dist_interval": {"from": "23", "to": "31"}}
    seed: 900044
  - id: "twin_HardBreakRoute_0"
    scenario_type: HardBreakRoute
    town: Town13
    weather_id: 5
    length_m: 142.9
    turn_deg: 80.0
    trigger_at_m: 13.5
    params: {}
    seed: 900045
  - id: "twin_HardBreakRoute_1"
    scenario_type: HardBreakRoute
    town: Town10HD
    weather_id: 11
    length_m: 107.8
    turn_deg: 89.0
    trigger_at_m: 11.6
    params: {}
    seed: 900046
  - id: "twin_HardBreakRoute_2"
    scenario_type: HardBreakRoute
    town: Town01
    weather_id: 5
    length_m: 140.3
    turn_deg: 0.0
    trigger_at_m: 13.8
    params: {}
    seed: 900047
  - id: "twin_HardBreakRoute_3"
    scenario_type: HardBreakRoute
    town: Town04
    weather_id: 6
    length_m: 137.4
    turn_deg: 41.0
    trigger_at_m: 13.4
    params: {}
    seed: 900048
  - id: "twin_HardBreakRoute_4"
    scenario_type: HardBreakRoute
    town: Town03
    weather_id: 7
    length_m: 130.2
    turn_deg: -51.0
    trigger_at_m: 10.8
    params: {}
    seed: 900049
  - id: "twin_HazardAtSideLane_0"
    scenario_type: HazardAtSideLane
    town: Town12
    weather_id: 16
    length_m: 112.3
    turn_deg: 0.0
    trigger_at_m: 9.7
    params: {"bicycle_drive_distance": "68", "bicycle_speed": "10", "distance": "51", "speed": "61"}
    seed: 900050
  - id: "twin_HazardAtSideLane_1"
    scenario_type: HazardAtSideLane
    town: Town12
    weather_id: 13
    length_m: 136.0
    turn_deg: 0.0
    trigger_at_m: 11.9
    params: {"bicycle_drive_distance": "107", "bicycle_speed": "6", "distance": "44", "speed": "41"}
    seed: 900051
  - id: "twin_HazardAtSideLane_2"
    scenario_type: HazardAtSideLane
    town: Town04
    weather_id: 17
    length_m: 166.8
    turn_deg: 76.0
    trigger_at_m: 18.0
    params: {"bicycle_drive_distance": "60", "bicycle_speed": "14", "distance": "36", "speed": "29"}
    seed: 900052
  - id: "twin_HazardAtSideLane_3"
    scenario_type: HazardAtSideLane
    town: Town05
    weather_id: 13
    length_m: 133.3
    turn_deg: 4.0
    trigger_at_m: 11.1
    params: {"bicycle_drive_distance": "69", "bicycle_speed": "7", "distance": "44", "speed": "51"}
    seed: 900053
  - id: "twin_HazardAtSideLane_4"
    scenario_type: HazardAtSideLane
    town: Town15
    weather_id: 8
    length_m: 117.1
    turn_deg: -47.0
    trigger_at_m: 14.0
    params: {"bicycle_drive_distance": "47", "bicycle_speed": "10", "distance": "44", "speed": "27"}
    seed: 900054
  - id: "twin_HazardAtSideLaneTwoWays_0"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town13
    weather_id: 2
    length_m: 123.6
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"bicycle_drive_distance": "98", "bicycle_speed": "8", "distance": "53", "frequency": "74"}
    seed: 900055
  - id: "twin_HazardAtSideLaneTwoWays_1"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town07
    weather_id: 1
    length_m: 145.1
    turn_deg: -51.0
    trigger_at_m: 12.0
    params: {"bicycle_drive_distance": "84", "bicycle_speed": "8", "distance": "39", "frequency": "88"}
    seed: 900056
  - id: "twin_HazardAtSideLaneTwoWays_2"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town03
    weather_id: 26
    length_m: 124.5
    turn_deg: -51.0
    trigger_at_m: 11.6
    params: {"bicycle_drive_distance": "96", "bicycle_speed": "10", "distance": "50", "frequency": "95"}
    seed: 900057
  - id: "twin_HazardAtSideLaneTwoWays_3"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town04
    weather_id: 20
    length_m: 148.2
    turn_deg: 71.0
    trigger_at_m: 14.6
    params: {"bicycle_drive_distance": "89", "bicycle_speed": "9", "distance": "43", "frequency": "82"}
    seed: 900058
  - id: "twin_HazardAtSideLaneTwoWays_4"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town05
    weather_id: 19
    length_m: 131.9
    turn_deg: 79.0
    trigger_at_m: 9.6
    params: {"bicycle_drive_distance": "90", "bicycle_speed": "11", "distance": "35", "frequency": "69"}
    seed: 900059
  - id: "twin_HighwayCutIn_0"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 11
    length_m: 111.5
    turn_deg: 0.0
    trigger_at_m: 8.7
    params: {}
    seed: 900060
  - id: "twin_HighwayCutIn_1"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 3
    length_m: 143.5
    turn_deg: 1.0
    trigger_at_m: 9.2
    params: {}
    seed: 900061
  - id: "twin_HighwayCutIn_2"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 7
    length_m: 115.7
    turn_deg: 0.0
    trigger_at_m: 2.2
    params: {}
    seed: 900062
  - id: "twin_HighwayCutIn_3"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 26
    length_m: 137.6
    turn_deg: 1.0
    trigger_at_m: 6.7
    params: {}
    seed: 900063
  - id: "twin_HighwayCutIn_4"
    scenario_type: HighwayCutIn
    town: Town13
    weather_id: 8
    length_m: 139.6
    turn_deg: 0.0
    trigger_at_m: 7.5
    params: {}
    seed: 900064
  - id: "twin_HighwayExit_0"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 24
    length_m: 97.4
    turn_deg: -65.0
    trigger_at_m: 0.0
    params: {"flow_speed": "14", "source_dist_interval": {"from": "19", "to": "36"}}
    seed: 900065
  - id: "twin_HighwayExit_1"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 19
    length_m: 96.8
    turn_deg: -10.0
    trigger_at_m: 3.5
    params: {"flow_speed": "10", "source_dist_interval": {"from": "22", "to": "44"}}
    seed: 900066
  - id: "twin_HighwayExit_2"
    scenario_type: HighwayExit
    town: Town13
    weather_id: 14
    length_m: 162.0
    turn_deg: 14.0
    trigger_at_m: 3.9
    params: {"flow_speed": "11", "source_dist_interval": {"from": "15", "to": "34"}}
    seed: 900067
  - id: "twin_HighwayExit_3"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 17
    length_m: 154.7
    turn_deg: -32.0
    trigger_at_m: 4.6
    params: {"flow_speed": "11", "source_dist_interval": {"from": "10", "to": "52"}}
    seed: 900068
  - id: "twin_HighwayExit_4"
    scenario_type: HighwayExit
    town: Town13
    weather_id: 23
    length_m: 148.4
    turn_deg: 20.0
    trigger_at_m: 3.3
    params: {"flow_speed": "13", "source_dist_interval": {"from": "19", "to": "40"}}
    seed: 900069
  - id: "twin_InterurbanActorFlow_0"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 2
    length_m: 166.0
    turn_deg: 20.0
    trigger_at_m: 8.1
    params: {"flow_speed": "18", "source_dist_interval": {"from": "60", "to": "74"}}
    seed: 900070
  - id: "twin_InterurbanActorFlow_1"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 20
    length_m: 113.0
    turn_deg: 43.0
    trigger_at_m: 3.7
    params: {"flow_speed": "15", "source_dist_interval": {"from": "48", "to": "100"}}
    seed: 900071
  - id: "twin_InterurbanActorFlow_2"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 22
    length_m: 139.6
    turn_deg: 16.0
    trigger_at_m: 7.7
    params: {"flow_speed": "18", "source_dist_interval": {"from": "40", "to": "105"}}
    seed: 900072
  - id: "twin_InterurbanActorFlow_3"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 22
    length_m: 120.9
    turn_deg: 37.0
    trigger_at_m: 4.7
    params: {"flow_speed": "15", "source_dist_interval": {"from": "54", "to": "96"}}
    seed: 900073
  - id: "twin_InterurbanActorFlow_4"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 15
    length_m: 106.9
    turn_deg: 43.0
    trigger_at_m: 4.0
    params: {"flow_speed": "14", "source_dist_interval": {"from": "52", "to": "94"}}
    seed: 900074
  - id: "twin_InterurbanAdvancedActorFlow_0"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 5
    length_m: 161.2
    turn_deg: -25.0
    trigger_at_m: 6.6
    params: {"direction": "right", "flow_speed": "15", "source_dist_interval": {"from": "47", "to": "72"}}
    seed: 900075
  - id: "twin_InterurbanAdvancedActorFlow_1"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 9
    length_m: 108.4
    turn_deg: -65.0
    trigger_at_m: 5.9
    params: {"direction": "right", "flow_speed": "17", "source_dist_interval": {"from": "29", "to": "100"}}
    seed: 900076
  - id: "twin_InterurbanAdvancedActorFlow_2"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 7
    length_m: 156.5
    turn_deg: -28.0
    trigger_at_m: 6.7
    params: {"direction": "right", "flow_speed": "16", "source_dist_interval": {"from": "45", "to": "79"}}
    seed: 900077
  - id: "twin_InterurbanAdvancedActorFlow_3"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 12
    length_m: 141.7
    turn_deg: -25.0
    trigger_at_m: 9.6
    params: {"direction": "right", "flow_speed": "20", "source_dist_interval": {"from": "40", "to": "97"}}
    seed: 900078
  - id: "twin_InterurbanAdvancedActorFlow_4"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 5
    length_m: 112.8
    turn_deg: -65.0
    trigger_at_m: 7.1
    params: {"direction": "right", "flow_speed": "17", "source_dist_interval": {"from": "30", "to": "107"}}
    seed: 900079
  - id: "twin_InvadingTurn_0"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 22
    length_m: 97.5
    turn_deg: 0.0
    trigger_at_m: 8.9
    params: {"distance": "51", "offset": "0.31"}
    seed: 900080
  - id: "twin_InvadingTurn_1"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 17
    length_m: 113.4
    turn_deg: -1.0
    trigger_at_m: 8.2
    params: {"distance": "41", "offset": "0.34"}
    seed: 900081
  - id: "twin_InvadingTurn_2"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 14
    length_m: 98.8
    turn_deg: -1.0
    trigger_at_m: 14.1
    params: {"distance": "52", "offset": "0.24"}
    seed: 900082
  - id: "twin_InvadingTurn_3"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 16
    length_m: 99.3
    turn_deg: 0.0
    trigger_at_m: 10.4
    params: {"distance": "43", "offset": "0.24"}
    seed: 900083
  - id: "twin_InvadingTurn_4"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 10
    length_m: 107.8
    turn_deg: 0.0
    trigger_at_m: 12.9
    params: {"distance": "49", "offset": "0.19"}
    seed: 900084
  - id: "twin_MergerIntoSlowTraffic_0"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 22
    length_m: 131.6
    turn_deg: -13.0
    trigger_at_m: 1.9
    params: {"flow_speed": "9", "source_dist_interval": {"from": "17", "to": "29"}}
    seed: 900085
  - id: "twin_MergerIntoSlowTraffic_1"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 17
    length_m: 134.4
    turn_deg: -34.0
    trigger_at_m: 6.3
    params: {"flow_speed": "7", "source_dist_interval": {"from": "12", "to": "40"}}
    seed: 900086
  - id: "twin_MergerIntoSlowTraffic_2"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 2
    length_m: 177.1
    turn_deg: -24.0
    trigger_at_m: 6.5
    params: {"flow_speed": "10", "source_dist_interval": {"from": "13", "to": "41"}}
    seed: 900087
  - id: "twin_MergerIntoSlowTraffic_3"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 9
    length_m: 225.1
    turn_deg: -26.0
    trigger_at_m: 1.7
    params: {"flow_speed": "9", "source_dist_interval": {"from": "12", "to": "42"}}
    seed: 900088
  - id: "twin_MergerIntoSlowTraffic_4"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 15
    length_m: 192.9
    turn_deg: 20.0
    trigger_at_m: 5.5
    params: {"flow_speed": "8", "source_dist_interval": {"from": "15", "to": "44"}}
    seed: 900089
  - id: "twin_MergerIntoSlowTrafficV2_0"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town12
    weather_id: 18
    length_m: 158.5
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "10", "to": "27"}}
    seed: 900090
  - id: "twin_MergerIntoSlowTrafficV2_1"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town13
    weather_id: 16
    length_m: 139.8
    turn_deg: 1.0
    trigger_at_m: 1.7
    params: {"flow_speed": "8", "source_dist_interval": {"from": "10", "to": "35"}}
    seed: 900091
  - id: "twin_MergerIntoSlowTrafficV2_2"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 14
    length_m: 134.5
    turn_deg: 0.0
    trigger_at_m: 4.3
    params: {"flow_speed": "11", "source_dist_interval": {"from": "13", "to": "29"}}
    seed: 900092
  - id: "twin_MergerIntoSlowTrafficV2_3"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 12
    length_m: 116.8
    turn_deg: 0.0
    trigger_at_m: 4.4
    params: {"flow_speed": "11", "source_dist_interval": {"from": "11", "to": "30"}}
    seed: 900093
  - id: "twin_MergerIntoSlowTrafficV2_4"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 23
    length_m: 151.9
    turn_deg: 0.0
    trigger_at_m: 5.1
    params: {"flow_speed": "9", "source_dist_interval": {"from": "15", "to": "35"}}
    seed: 900094
  - id: "twin_NonSignalizedJunctionLeftTurn_0"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 5
    length_m: 79.6
    turn_deg: 91.0
    trigger_at_m: 6.6
    params: {"flow_speed": "11", "source_dist_interval": {"from": "14", "to": "22"}}
    seed: 900095
  - id: "twin_NonSignalizedJunctionLeftTurn_1"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 0
    length_m: 75.0
    turn_deg: 108.0
    trigger_at_m: 4.7
    params: {"flow_speed": "7", "source_dist_interval": {"from": "20", "to": "28"}}
    seed: 900096
  - id: "twin_NonSignalizedJunctionLeftTurn_2"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 13
    length_m: 75.4
    turn_deg: 90.0
    trigger_at_m: 0.0
    params: {"flow_speed": "10", "source_dist_interval": {"from": "20", "to": "28"}}
    seed: 900097
  - id: "twin_NonSignalizedJunctionLeftTurn_3"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 24
    length_m: 69.1
    turn_deg: 90.0
    trigger_at_m: 6.9
    params: {"flow_speed": "10", "source_dist_interval": {"from": "20", "to": "32"}}
    seed: 900098
  - id: "twin_NonSignalizedJunctionLeftTurn_4"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town03
    weather_id: 8
    length_m: 75.7
    turn_deg: 91.0
    trigger_at_m: 4.5
    params: {"flow_speed": "10", "source_dist_interval": {"from": "25", "to": "35"}}
    seed: 900099
  - id: "twin_NonSignalizedJunctionLeftTurnEnterFlow_0"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 1
    length_m: 75.0
    turn_deg: 90.0
    trigger_at_m: 3.3
    params: {"flow_speed": "9", "source_dist_interval": {"from": "18", "to": "23"}}
    seed: 900100
  - id: "twin_NonSignalizedJunctionLeftTurnEnterFlow_1"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 25
    length_m: 71.8
    turn_deg: 90.0
    trigger_at_m: 8.3
    params: {"flow_speed": "7", "source_dist_interval": {"from": "16", "to": "31"}}
    seed: 900101
  - id: "twin_NonSignalizedJunctionLeftTurnEnterFlow_2"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 16
    length_m: 81.8
    turn_deg: 89.0
    trigger_at_m: 4.5
    params: {"flow_speed": "9", "source_dist_interval": {"from": "18", "to": "32"}}
    seed: 900102
  - id: "twin_NonSignalizedJunctionLeftTurnEnterFlow_3"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 15
    length_m: 82.4
    turn_deg: 91.0
    trigger_at_m: 7.3
    params: {"flow_speed": "8", "source_dist_interval": {"from": "14", "to": "23"}}
    seed: 900103
  - id: "twin_NonSignalizedJunctionLeftTurnEnterFlow_4"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 2
    length_m: 79.4
    turn_deg: 88.0
    trigger_at_m: 3.8
    params: {"flow_speed": "9", "source_dist_interval": {"from": "14", "to": "21"}}
    seed: 900104
  - id: "twin_NonSignalizedJunctionRightTurn_0"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town12
    weather_id: 2
    length_m: 68.2
    turn_deg: -91.0
    trigger_at_m: 2.4
    params: {"flow_speed": "8", "source_dist_interval": {"from": "24", "to": "25"}}
    seed: 900105
  - id: "twin_NonSignalizedJunctionRightTurn_1"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town12
    weather_id: 24
    length_m: 78.0
    turn_deg: -89.0
    trigger_at_m: 4.1
    params: {"flow_speed": "12", "source_dist_interval": {"from": "22", "to": "31"}}
    seed: 900106
  - id: "twin_NonSignalizedJunctionRightTurn_2"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 14
    length_m: 77.3
    turn_deg: -89.0
    trigger_at_m: 6.1
    params: {"flow_speed": "8", "source_dist_interval": {"from": "22", "to": "34"}}
    seed: 900107
  - id: "twin_NonSignalizedJunctionRightTurn_3"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 17
    length_m: 75.2
    turn_deg: -95.0
    trigger_at_m: 0.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "22", "to": "29"}}
    seed: 900108
  - id: "twin_NonSignalizedJunctionRightTurn_4"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 25
    length_m: 76.0
    turn_deg: -89.0
    trigger_at_m: 6.6
    params: {"flow_speed": "9", "source_dist_interval": {"from": "18", "to": "26"}}
    seed: 900109
  - id: "twin_OppositeVehicleRunningRedLight_0"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 21
    length_m: 73.2
    turn_deg: 90.0
    trigger_at_m: 4.0
    params: {"direction": "opposite"}
    seed: 900110
  - id: "twin_OppositeVehicleRunningRedLight_1"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 3
    length_m: 81.5
    turn_deg: 1.0
    trigger_at_m: 6.2
    params: {"direction": "left"}
    seed: 900111
  - id: "twin_OppositeVehicleRunningRedLight_2"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 3
    length_m: 85.3
    turn_deg: 1.0
    trigger_at_m: 6.8
    params: {"direction": "left"}
    seed: 900112
  - id: "twin_OppositeVehicleRunningRedLight_3"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town04
    weather_id: 20
    length_m: 80.7
    turn_deg: 1.0
    trigger_at_m: 11.0
    params: {"direction": "right"}
    seed: 900113
  - id: "twin_OppositeVehicleRunningRedLight_4"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town03
    weather_id: 8
    length_m: 73.6
    turn_deg: -89.0
    trigger_at_m: 5.3
    params: {"direction": "right"}
    seed: 900114
  - id: "twin_OppositeVehicleTakingPriority_0"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 9
    length_m: 72.9
    turn_deg: 90.0
    trigger_at_m: 2.3
    params: {"direction": "right"}
    seed: 900115
  - id: "twin_OppositeVehicleTakingPriority_1"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 0
    length_m: 82.6
    turn_deg: 90.0
    trigger_at_m: 5.0
    params: {"direction": "right"}
    seed: 900116
  - id: "twin_OppositeVehicleTakingPriority_2"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 11
    length_m: 78.9
    turn_deg: 88.0
    trigger_at_m: 8.3
    params: {"direction": "right"}
    seed: 900117
  - id: "twin_OppositeVehicleTakingPriority_3"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 9
    length_m: 80.0
    turn_deg: 91.0
    trigger_at_m: 4.2
    params: {"direction": "right"}
    seed: 900118
  - id: "twin_OppositeVehicleTakingPriority_4"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 6
    length_m: 72.9
    turn_deg: -91.0
    trigger_at_m: 8.0
    params: {"direction": "left"}
    seed: 900119
  - id: "twin_ParkedObstacle_0"
    scenario_type: ParkedObstacle
    town: Town12
    weather_id: 22
    length_m: 126.9
    turn_deg: 0.0
    trigger_at_m: 11.0
    params: {"direction": "right", "distance": "46", "speed": "41"}
    seed: 900120
  - id: "twin_ParkedObstacle_1"
    scenario_type: ParkedObstacle
    town: Town12
    weather_id: 11
    length_m: 138.7
    turn_deg: 1.0
    trigger_at_m: 12.8
    params: {"direction": "right", "distance": "42", "speed": "70"}
    seed: 900121
  - id: "twin_ParkedObstacle_2"
    scenario_type: ParkedObstacle
    town: Town06
    weather_id: 14
    length_m: 146.3
    turn_deg: 1.0
    trigger_at_m: 10.5
    params: {"direction": "right", "distance": "50", "speed": "45"}
    seed: 900122
  - id: "twin_ParkedObstacle_3"
    scenario_type: ParkedObstacle
    town: Town05
    weather_id: 15
    length_m: 144.1
    turn_deg: 57.0
    trigger_at_m: 9.9
    params: {"direction": "right", "distance": "37", "speed": "36"}
    seed: 900123
  - id: "twin_ParkedObstacle_4"
    scenario_type: ParkedObstacle
    town: Town15
    weather_id: 23
    length_m: 144.7
    turn_deg: 59.0
    trigger_at_m: 10.0
    params: {"direction": "right", "distance": "35", "speed": "61"}
    seed: 900124
  - id: "twin_ParkedObstacleTwoWays_0"
    scenario_type: ParkedObstacleTwoWays
    town: Town12
    weather_id: 4
    length_m: 124.1
    turn_deg: 0.0
    trigger_at_m: 11.4
    params: {"distance": "46", "frequency": {"from": "30", "to": "156"}}
    seed: 900125
  - id: "twin_ParkedObstacleTwoWays_1"
    scenario_type: ParkedObstacleTwoWays
    town: Town12
    weather_id: 2
    length_m: 115.7
    turn_deg: -17.0
    trigger_at_m: 16.6
    params: {"distance": "39", "frequency": {"from": "31", "to": "130"}}
    seed: 900126
  - id: "twin_ParkedObstacleTwoWays_2"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 5
    length_m: 130.8
    turn_deg: 0.0
    trigger_at_m: 14.0
    params: {"distance": "35", "frequency": {"from": "48", "to": "152"}}
    seed: 900127
  - id: "twin_ParkedObstacleTwoWays_3"
    scenario_type: ParkedObstacleTwoWays
    town: Town11
    weather_id: 1
    length_m: 102.3
    turn_deg: 4.0
    trigger_at_m: 13.5
    params: {"distance": "35", "frequency": {"from": "47", "to": "117"}}
    seed: 900128
  - id: "twin_ParkedObstacleTwoWays_4"
    scenario_type: ParkedObstacleTwoWays
    town: Town03
    weather_id: 21
    length_m: 135.0
    turn_deg: -51.0
    trigger_at_m: 14.1
    params: {"distance": "44", "frequency": {"from": "44", "to": "107"}}
    seed: 900129
  - id: "twin_ParkingCrossingPedestrian_0"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 21
    length_m: 142.2
    turn_deg: 1.0
    trigger_at_m: 10.7
    params: {"crossing_angle": "12", "direction": "right", "distance": "34"}
    seed: 900130
  - id: "twin_ParkingCrossingPedestrian_1"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 23
    length_m: 125.0
    turn_deg: 0.0
    trigger_at_m: 11.0
    params: {"crossing_angle": "1", "direction": "right", "distance": "40"}
    seed: 900131
  - id: "twin_ParkingCrossingPedestrian_2"
    scenario_type: ParkingCrossingPedestrian
    town: Town12
    weather_id: 8
    length_m: 142.4
    turn_deg: 0.0
    trigger_at_m: 11.3
    params: {"crossing_angle": "2", "direction": "right", "distance": "40"}
    seed: 900132
  - id: "twin_ParkingCrossingPedestrian_3"
    scenario_type: ParkingCrossingPedestrian
    town: Town03
    weather_id: 12
    length_m: 128.3
    turn_deg: 58.0
    trigger_at_m: 11.6
    params: {"crossing_angle": "7", "direction": "right", "distance": "49"}
    seed: 900133
  - id: "twin_ParkingCrossingPedestrian_4"
    scenario_type: ParkingCrossingPedestrian
    town: Town02
    weather_id: 24
    length_m: 99.3
    turn_deg: 0.0
    trigger_at_m: 14.5
    params: {"crossing_angle": "14", "direction": "right", "distance": "38"}
    seed: 900134
  - id: "twin_ParkingCutIn_0"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 23
    length_m: 136.9
    turn_deg: 0.0
    trigger_at_m: 16.6
    params: {"direction": "left"}
    seed: 900135
  - id: "twin_ParkingCutIn_1"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 0
    length_m: 145.3
    turn_deg: 0.0
    trigger_at_m: 13.0
    params: {"direction": "right"}
    seed: 900136
  - id: "twin_ParkingCutIn_2"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 19
    length_m: 125.4
    turn_deg: 0.0
    trigger_at_m: 11.2
    params: {"direction": "right"}
    seed: 900137
  - id: "twin_ParkingCutIn_3"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 8
    length_m: 142.3
    turn_deg: 0.0
    trigger_at_m: 13.4
    params: {"direction": "right"}
    seed: 900138
  - id: "twin_ParkingCutIn_4"
    scenario_type: ParkingCutIn
    town: Town05
    weather_id: 6
    length_m: 124.8
    turn_deg: 89.0
    trigger_at_m: 10.8
    params: {"direction": "right"}
    seed: 900139
  - id: "twin_ParkingExit_0"
    scenario_type: ParkingExit
    town: Town12
    weather_id: 13
    length_m: 131.1
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "9", "direction": "right", "front_vehicle_distance": "11"}
    seed: 900140
  - id: "twin_ParkingExit_1"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 3
    length_m: 134.1
    turn_deg: 1.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "10", "direction": "right", "front_vehicle_distance": "11"}
    seed: 900141
  - id: "twin_ParkingExit_2"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 0
    length_m: 145.3
    turn_deg: -1.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "10", "direction": "right", "front_vehicle_distance": "8"}
    seed: 900142
  - id: "twin_ParkingExit_3"
    scenario_type: ParkingExit
    town: Town03
    weather_id: 25
    length_m: 141.4
    turn_deg: 69.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "10", "direction": "right", "front_vehicle_distance": "9"}
    seed: 900143
  - id: "twin_ParkingExit_4"
    scenario_type: ParkingExit
    town: Town03
    weather_id: 13
    length_m: 119.8
    turn_deg: -51.0
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "8", "direction": "right", "front_vehicle_distance": "11"}
    seed: 900144
  - id: "twin_PedestrianCrossing_0"
    scenario_type: PedestrianCrossing
    town: Town12
    weather_id: 25
    length_m: 82.5
    turn_deg: 0.0
    trigger_at_m: 5.5
    params: {}
    seed: 900145
  - id: "twin_PedestrianCrossing_1"
    scenario_type: PedestrianCrossing
    town: Town07
    weather_id: 10
    length_m: 94.6
    turn_deg: 1.0
    trigger_at_m: 4.5
    params: {}
    seed: 900146
  - id: "twin_PedestrianCrossing_2"
    scenario_type: PedestrianCrossing
    town: Town03
    weather_id: 20
    length_m: 77.6
    turn_deg: -110.0
    trigger_at_m: 7.9
    params: {}
    seed: 900147
  - id: "twin_PedestrianCrossing_3"
    scenario_type: PedestrianCrossing
    town: Town04
    weather_id: 17
    length_m: 60.0
    turn_deg: -91.0
    trigger_at_m: 3.8
    params: {}
    seed: 900148
  - id: "twin_PedestrianCrossing_4"
    scenario_type: PedestrianCrossing
    town: Town11
    weather_id: 10
    length_m: 59.7
    turn_deg: -87.0
    trigger_at_m: 5.0
    params: {}
    seed: 900149
  - id: "twin_SequentialLaneChange_0"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 20
    length_m: 111.7
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 900150
  - id: "twin_SequentialLaneChange_1"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 20
    length_m: 119.2
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 900151
  - id: "twin_SequentialLaneChange_2"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 0
    length_m: 129.6
    turn_deg: 2.0
    trigger_at_m: 0.0
    params: {}
    seed: 900152
  - id: "twin_SequentialLaneChange_3"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 11
    length_m: 119.9
    turn_deg: 1.0
    trigger_at_m: 0.0
    params: {}
    seed: 900153
  - id: "twin_SequentialLaneChange_4"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 11
    length_m: 112.0
    turn_deg: 0.0
    trigger_at_m: 0.0
    params: {}
    seed: 900154
  - id: "twin_SignalizedJunctionLeftTurn_0"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 20
    length_m: 81.9
    turn_deg: 90.0
    trigger_at_m: 10.1
    params: {"flow_speed": "9", "source_dist_interval": {"from": "16", "to": "28"}}
    seed: 900155
  - id: "twin_SignalizedJunctionLeftTurn_1"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 22
    length_m: 61.9
    turn_deg: 91.0
    trigger_at_m: 2.4
    params: {"flow_speed": "11", "source_dist_interval": {"from": "16", "to": "27"}}
    seed: 900156
  - id: "twin_SignalizedJunctionLeftTurn_2"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 12
    length_m: 75.7
    turn_deg: 91.0
    trigger_at_m: 8.1
    params: {"flow_speed": "10", "source_dist_interval": {"from": "22", "to": "27"}}
    seed: 900157
  - id: "twin_SignalizedJunctionLeftTurn_3"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 12
    length_m: 66.2
    turn_deg: 90.0
    trigger_at_m: 4.7
    params: {"flow_speed": "10", "source_dist_interval": {"from": "17", "to": "32"}}
    seed: 900158
  - id: "twin_SignalizedJunctionLeftTurn_4"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 0
    length_m: 75.7
    turn_deg: 90.0
    trigger_at_m: 1.7
    params: {"flow_speed": "9", "source_dist_interval": {"from": "20", "to": "30"}}
    seed: 900159
  - id: "twin_SignalizedJunctionLeftTurnEnterFlow_0"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 20
    length_m: 88.4
    turn_deg: 93.0
    trigger_at_m: 6.6
    params: {"flow_speed": "9", "source_dist_interval": {"from": "25", "to": "33"}}
    seed: 900160
  - id: "twin_SignalizedJunctionLeftTurnEnterFlow_1"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town15
    weather_id: 21
    length_m: 78.3
    turn_deg: 113.0
    trigger_at_m: 4.1
    params: {"flow_speed": "12", "source_dist_interval": {"from": "17", "to": "26"}}
    seed: 900161
  - id: "twin_SignalizedJunctionLeftTurnEnterFlow_2"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 2
    length_m: 68.1
    turn_deg: 90.0
    trigger_at_m: 5.8
    params: {"flow_speed": "8", "source_dist_interval": {"from": "22", "to": "23"}}
    seed: 900162
  - id: "twin_SignalizedJunctionLeftTurnEnterFlow_3"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 7
    length_m: 83.3
    turn_deg: 90.0
    trigger_at_m: 7.6
    params: {"flow_speed": "11", "source_dist_interval": {"from": "27", "to": "28"}}
    seed: 900163
  - id: "twin_SignalizedJunctionLeftTurnEnterFlow_4"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 26
    length_m: 82.5
    turn_deg: 94.0
    trigger_at_m: 6.8
    params: {"flow_speed": "11", "source_dist_interval": {"from": "18", "to": "26"}}
    seed: 900164
  - id: "twin_SignalizedJunctionRightTurn_0"
    scenario_type: SignalizedJunctionRightTurn
    town: Town12
    weather_id: 3
    length_m: 69.0
    turn_deg: -90.0
    trigger_at_m: 6.8
    params: {"flow_speed": "13", "source_dist_interval": {"from": "27", "to": "28"}}
    seed: 900165
  - id: "twin_SignalizedJunctionRightTurn_1"
    scenario_type: SignalizedJunctionRightTurn
    town: Town12
    weather_id: 1
    length_m: 65.8
    turn_deg: -90.0
    trigger_at_m: 0.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "16", "to": "31"}}
    seed: 900166
  - id: "twin_SignalizedJunctionRightTurn_2"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 23
    length_m: 70.6
    turn_deg: -88.0
    trigger_at_m: 10.5
    params: {"flow_speed": "13", "source_dist_interval": {"from": "25", "to": "44"}}
    seed: 900167
  - id: "twin_SignalizedJunctionRightTurn_3"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 5
    length_m: 80.5
    turn_deg: -91.0
    trigger_at_m: 6.6
    params: {"flow_speed": "17", "source_dist_interval": {"from": "23", "to": "28"}}
    seed: 900168
  - id: "twin_SignalizedJunctionRightTurn_4"
    scenario_type: SignalizedJunctionRightTurn
    town: Town15
    weather_id: 15
    length_m: 74.2
    turn_deg: -87.0
    trigger_at_m: 9.0
    params: {"flow_speed": "15", "source_dist_interval": {"from": "24", "to": "27"}}
    seed: 900169
  - id: "twin_StaticCutIn_0"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 12
    length_m: 141.0
    turn_deg: 5.0
    trigger_at_m: 10.3
    params: {"direction": "right", "distance": "43"}
    seed: 900170
  - id: "twin_StaticCutIn_1"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 20
    length_m: 137.7
    turn_deg: 0.0
    trigger_at_m: 13.0
    params: {"direction": "right", "distance": "49"}
    seed: 900171
  - id: "twin_StaticCutIn_2"
    scenario_type: StaticCutIn
    town: Town06
    weather_id: 13
    length_m: 140.8
    turn_deg: -166.0
    trigger_at_m: 11.1
    params: {"direction": "right", "distance": "46"}
    seed: 900172
  - id: "twin_StaticCutIn_3"
    scenario_type: StaticCutIn
    town: Town05
    weather_id: 21
    length_m: 148.8
    turn_deg: 56.0
    trigger_at_m: 8.1
    params: {"direction": "right", "distance": "46"}
    seed: 900173
  - id: "twin_StaticCutIn_4"
    scenario_type: StaticCutIn
    town: Town15
    weather_id: 9
    length_m: 123.7
    turn_deg: 46.0
    trigger_at_m: 14.2
    params: {"direction": "right", "distance": "45"}
    seed: 900174
  - id: "twin_T_Junction_0"
    scenario_type: T_Junction
    town: Town07
    weather_id: 12
    length_m: 68.5
    turn_deg: 89.0
    trigger_at_m: 26.4
    params: {}
    seed: 900175
  - id: "twin_T_Junction_1"
    scenario_type: T_Junction
    town: Town01
    weather_id: 15
    length_m: 118.4
    turn_deg: -90.0
    trigger_at_m: 19.1
    params: {}
    seed: 900176
  - id: "twin_T_Junction_2"
    scenario_type: T_Junction
    town: Town02
    weather_id: 21
    length_m: 74.0
    turn_deg: 90.0
    trigger_at_m: 20.1
    params: {}
    seed: 900177
  - id: "twin_T_Junction_3"
    scenario_type: T_Junction
    town: Town04
    weather_id: 12
    length_m: 91.4
    turn_deg: -39.0
    trigger_at_m: 28.0
    params: {}
    seed: 900178
  - id: "twin_T_Junction_4"
    scenario_type: T_Junction
    town: Town10HD
    weather_id: 21
    length_m: 151.5
    turn_deg: -55.0
    trigger_at_m: 19.2
    params: {}
    seed: 900179
  - id: "twin_VanillaNonSignalizedTurn_0"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 26
    length_m: 58.9
    turn_deg: -90.0
    trigger_at_m: 4.4
    params: {}
    seed: 900180
  - id: "twin_VanillaNonSignalizedTurn_1"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 22
    length_m: 65.4
    turn_deg: -90.0
    trigger_at_m: 4.8
    params: {}
    seed: 900181
  - id: "twin_VanillaNonSignalizedTurn_2"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 4
    length_m: 59.9
    turn_deg: -93.0
    trigger_at_m: 4.5
    params: {}
    seed: 900182
  - id: "twin_VanillaNonSignalizedTurn_3"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 26
    length_m: 55.3
    turn_deg: -87.0
    trigger_at_m: 3.2
    params: {}
    seed: 900183
  - id: "twin_VanillaNonSignalizedTurn_4"
    scenario_type: VanillaNonSignalizedTurn
    town: Town13
    weather_id: 17
    length_m: 54.9
    turn_deg: -90.0
    trigger_at_m: 4.4
    params: {}
    seed: 900184
  - id: "twin_VanillaNonSignalizedTurnEncounterStopsign_0"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 21
    length_m: 49.3
    turn_deg: 90.0
    trigger_at_m: 4.7
    params: {}
    seed: 900185
  - id: "twin_VanillaNonSignalizedTurnEncounterStopsign_1"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 17
    length_m: 55.1
    turn_deg: 87.0
    trigger_at_m: 4.4
    params: {}
    seed: 900186
  - id: "twin_VanillaNonSignalizedTurnEncounterStopsign_2"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 4
    length_m: 59.6
    turn_deg: 90.0
    trigger_at_m: 3.3
    params: {}
    seed: 900187
  - id: "twin_VanillaNonSignalizedTurnEncounterStopsign_3"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 14
    length_m: 56.2
    turn_deg: 90.0
    trigger_at_m: 3.8
    params: {}
    seed: 900188
  - id: "twin_VanillaNonSignalizedTurnEncounterStopsign_4"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 17
    length_m: 65.1
    turn_deg: 90.0
    trigger_at_m: 3.7
    params: {}
    seed: 900189
  - id: "twin_VanillaSignalizedTurnEncounterGreenLight_0"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 26
    length_m: 58.8
    turn_deg: 90.0
    trigger_at_m: 3.9
    params: {}
    seed: 900190
  - id: "twin_VanillaSignalizedTurnEncounterGreenLight_1"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 10
    length_m: 53.8
    turn_deg: 93.0
    trigger_at_m: 3.3
    params: {}
    seed: 900191
  - id: "twin_VanillaSignalizedTurnEncounterGreenLight_2"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 4
    length_m: 50.9
    turn_deg: 90.0
    trigger_at_m: 4.7
    params: {}
    seed: 900192
  - id: "twin_VanillaSignalizedTurnEncounterGreenLight_3"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 0
    length_m: 52.3
    turn_deg: -93.0
    trigger_at_m: 4.2
    params: {}
    seed: 900193
  - id: "twin_VanillaSignalizedTurnEncounterGreenLight_4"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 0
    length_m: 49.7
    turn_deg: -87.0
    trigger_at_m: 3.9
    params: {}
    seed: 900194
  - id: "twin_VanillaSignalizedTurnEncounterRedLight_0"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 1
    length_m: 57.1
    turn_deg: 89.0
    trigger_at_m: 4.3
    params: {}
    seed: 900195
  - id: "twin_VanillaSignalizedTurnEncounterRedLight_1"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 11
    length_m: 54.7
    turn_deg: -90.0
    trigger_at_m: 3.9
    params: {}
    seed: 900196
  - id: "twin_VanillaSignalizedTurnEncounterRedLight_2"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 10
    length_m: 64.2
    turn_deg: -87.0
    trigger_at_m: 3.3
    params: {}
    seed: 900197
  - id: "twin_VanillaSignalizedTurnEncounterRedLight_3"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 9
    length_m: 57.9
    turn_deg: 93.0
    trigger_at_m: 4.8
    params: {}
    seed: 900198
  - id: "twin_VanillaSignalizedTurnEncounterRedLight_4"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 11
    length_m: 49.3
    turn_deg: -90.0
    trigger_at_m: 3.8
    params: {}
    seed: 900199
  - id: "twin_VehicleOpensDoorTwoWays_0"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 4
    length_m: 129.8
    turn_deg: 0.0
    trigger_at_m: 11.4
    params: {"distance": "38", "frequency": {"from": "41", "to": "97"}}
    seed: 900200
  - id: "twin_VehicleOpensDoorTwoWays_1"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 17
    length_m: 140.6
    turn_deg: -4.0
    trigger_at_m: 11.9
    params: {"distance": "62", "frequency": {"from": "34", "to": "96"}}
    seed: 900201
  - id: "twin_VehicleOpensDoorTwoWays_2"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 21
    length_m: 135.6
    turn_deg: -1.0
    trigger_at_m: 11.1
    params: {"distance": "63", "frequency": {"from": "28", "to": "81"}}
    seed: 900202
  - id: "twin_VehicleOpensDoorTwoWays_3"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 16
    length_m: 132.0
    turn_deg: -26.0
    trigger_at_m: 8.1
    params: {"distance": "41", "frequency": {"from": "26", "to": "101"}}
    seed: 900203
  - id: "twin_VehicleOpensDoorTwoWays_4"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town11
    weather_id: 19
    length_m: 101.1
    turn_deg: 0.0
    trigger_at_m: 15.0
    params: {"distance": "54", "frequency": {"from": "27", "to": "89"}}
    seed: 900204
  - id: "twin_VehicleTurningRoute_0"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 23
    length_m: 75.2
    turn_deg: 90.0
    trigger_at_m: 5.3
    params: {}
    seed: 900205
  - id: "twin_VehicleTurningRoute_1"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 22
    length_m: 67.3
    turn_deg: 90.0
    trigger_at_m: 3.9
    params: {}
    seed: 900206
  - id: "twin_VehicleTurningRoute_2"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 9
    length_m: 66.1
    turn_deg: -90.0
    trigger_at_m: 2.0
    params: {}
    seed: 900207
  - id: "twin_VehicleTurningRoute_3"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 1
    length_m: 74.6
    turn_deg: 91.0
    trigger_at_m: 8.3
    params: {}
    seed: 900208
  - id: "twin_VehicleTurningRoute_4"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 10
    length_m: 77.3
    turn_deg: 77.0
    trigger_at_m: 2.2
    params: {}
    seed: 900209
  - id: "twin_VehicleTurningRoutePedestrian_0"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 16
    length_m: 74.0
    turn_deg: 90.0
    trigger_at_m: 4.8
    params: {}
    seed: 900210
  - id: "twin_VehicleTurningRoutePedestrian_1"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 18
    length_m: 77.5
    turn_deg: 91.0
    trigger_at_m: 4.4
    params: {}
    seed: 900211
  - id: "twin_VehicleTurningRoutePedestrian_2"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 26
    length_m: 71.6
    turn_deg: -76.0
    trigger_at_m: 4.7
    params: {}
    seed: 900212
  - id: "twin_VehicleTurningRoutePedestrian_3"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 10
    length_m: 70.7
    turn_deg: 90.0
    trigger_at_m: 6.7
    params: {}
    seed: 900213
  - id: "twin_VehicleTurningRoutePedestrian_4"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 7
    length_m: 79.0
    turn_deg: 90.0
    trigger_at_m: 3.3
    params: {}
    seed: 900214
  - id: "twin_YieldToEmergencyVehicle_0"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 24
    length_m: 114.2
    turn_deg: 0.0
    trigger_at_m: 8.5
    params: {"distance": "25"}
    seed: 900215
  - id: "twin_YieldToEmergencyVehicle_1"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 16
    length_m: 110.0
    turn_deg: 0.0
    trigger_at_m: 9.6
    params: {"distance": "24"}
    seed: 900216
  - id: "twin_YieldToEmergencyVehicle_2"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 11
    length_m: 96.9
    turn_deg: 1.0
    trigger_at_m: 11.4
    params: {"distance": "23"}
    seed: 900217
  - id: "twin_YieldToEmergencyVehicle_3"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 19
    length_m: 110.5
    turn_deg: 3.0
    trigger_at_m: 9.6
    params: {"distance": "27"}
    seed: 900218
  - id: "twin_YieldToEmergencyVehicle_4"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 13
    length_m: 104.0
    turn_deg: -1.0
    trigger_at_m: 10.4
    params: {"distance": "35"}
    seed: 900219
