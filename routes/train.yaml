name: train
description: >
  Training routes: 6 per scenario type, drawn from the type's whole range (caad-sim routes generate, seed 0),
  each outside the exclusion zone of every bench220 route of its type (no route within 10 % on
  every numeric parameter and 10 degrees of turn); seeds that no evaluation route uses.
routes:
  - id: "train_Accident_0"
    scenario_type: Accident
    town: Town13
    weather_id: 12
    length_m: 145.2
    turn_deg: 92.3
    trigger_at_m: 9.4
    params: {"direction": "right", "distance": "40", "speed": "50"}
    seed: 900000
  - id: "train_Accident_1"
    scenario_type: Accident
    town: Town12
    weather_id: 22
    length_m: 142.6
    turn_deg: 87.8
    trigger_at_m: 9.6
    params: {"direction": "right", "distance": "38", "speed": "50"}
    seed: 900001
  - id: "train_Accident_2"
    scenario_type: Accident
    town: Town13
    weather_id: 0
    length_m: 149.7
    turn_deg: 92.5
    trigger_at_m: 7.7
    params: {"direction": "right", "distance": "44", "speed": "53"}
    seed: 900002
  - id: "train_Accident_3"
    scenario_type: Accident
    town: Town13
    weather_id: 14
    length_m: 123.3
    turn_deg: 76.9
    trigger_at_m: 9.7
    params: {"direction": "right", "distance": "48", "speed": "67"}
    seed: 900003
  - id: "train_Accident_4"
    scenario_type: Accident
    town: Town10HD
    weather_id: 18
    length_m: 90.8
    turn_deg: -2.9
    trigger_at_m: 11.6
    params: {"direction": "right", "distance": "39", "speed": "42"}
    seed: 900004
  - id: "train_Accident_5"
    scenario_type: Accident
    town: Town10HD
    weather_id: 15
    length_m: 135.4
    turn_deg: -5.0
    trigger_at_m: 7.7
    params: {"direction": "right", "distance": "33", "speed": "46"}
    seed: 900005
  - id: "train_AccidentTwoWays_0"
    scenario_type: AccidentTwoWays
    town: Town15
    weather_id: 22
    length_m: 90.5
    turn_deg: -2.6
    trigger_at_m: 11.0
    params: {"distance": "38", "frequency": {"from": "51", "to": "90"}}
    seed: 900006
  - id: "train_AccidentTwoWays_1"
    scenario_type: AccidentTwoWays
    town: Town13
    weather_id: 2
    length_m: 100.1
    turn_deg: 2.6
    trigger_at_m: 12.5
    params: {"distance": "36", "frequency": {"from": "55", "to": "176"}}
    seed: 900007
  - id: "train_AccidentTwoWays_2"
    scenario_type: AccidentTwoWays
    town: Town12
    weather_id: 17
    length_m: 151.6
    turn_deg: 6.8
    trigger_at_m: 10.2
    params: {"distance": "35", "frequency": {"from": "69", "to": "181"}}
    seed: 900008
  - id: "train_AccidentTwoWays_3"
    scenario_type: AccidentTwoWays
    town: Town15
    weather_id: 14
    length_m: 95.9
    turn_deg: -92.0
    trigger_at_m: 17.1
    params: {"distance": "54", "frequency": {"from": "62", "to": "201"}}
    seed: 900009
  - id: "train_AccidentTwoWays_4"
    scenario_type: AccidentTwoWays
    town: Town12
    weather_id: 14
    length_m: 142.8
    turn_deg: 14.5
    trigger_at_m: 13.5
    params: {"distance": "53", "frequency": {"from": "62", "to": "94"}}
    seed: 900010
  - id: "train_AccidentTwoWays_5"
    scenario_type: AccidentTwoWays
    town: Town05
    weather_id: 26
    length_m: 152.9
    turn_deg: -11.9
    trigger_at_m: 12.6
    params: {"distance": "51", "frequency": {"from": "30", "to": "206"}}
    seed: 900011
  - id: "train_BlockedIntersection_0"
    scenario_type: BlockedIntersection
    town: Town11
    weather_id: 8
    length_m: 72.8
    turn_deg: 67.4
    trigger_at_m: 5.4
    params: {}
    seed: 900012
  - id: "train_BlockedIntersection_1"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 15
    length_m: 67.7
    turn_deg: 57.0
    trigger_at_m: 8.1
    params: {}
    seed: 900013
  - id: "train_BlockedIntersection_2"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 2
    length_m: 56.9
    turn_deg: 74.2
    trigger_at_m: 4.7
    params: {}
    seed: 900014
  - id: "train_BlockedIntersection_3"
    scenario_type: BlockedIntersection
    town: Town12
    weather_id: 7
    length_m: 57.1
    turn_deg: -60.8
    trigger_at_m: 10.9
    params: {}
    seed: 900015
  - id: "train_BlockedIntersection_4"
    scenario_type: BlockedIntersection
    town: Town11
    weather_id: 22
    length_m: 101.1
    turn_deg: -59.1
    trigger_at_m: 8.0
    params: {}
    seed: 900016
  - id: "train_BlockedIntersection_5"
    scenario_type: BlockedIntersection
    town: Town04
    weather_id: 2
    length_m: 79.8
    turn_deg: -101.6
    trigger_at_m: 4.0
    params: {}
    seed: 900017
  - id: "train_ConstructionObstacle_0"
    scenario_type: ConstructionObstacle
    town: Town06
    weather_id: 17
    length_m: 148.9
    turn_deg: 33.0
    trigger_at_m: 16.6
    params: {"direction": "right", "distance": "45", "speed": "64"}
    seed: 900018
  - id: "train_ConstructionObstacle_1"
    scenario_type: ConstructionObstacle
    town: Town12
    weather_id: 10
    length_m: 165.9
    turn_deg: 38.1
    trigger_at_m: 10.2
    params: {"direction": "right", "distance": "54", "speed": "58"}
    seed: 900019
  - id: "train_ConstructionObstacle_2"
    scenario_type: ConstructionObstacle
    town: Town04
    weather_id: 18
    length_m: 164.0
    turn_deg: 37.2
    trigger_at_m: 11.0
    params: {"direction": "right", "distance": "54", "speed": "48"}
    seed: 900020
  - id: "train_ConstructionObstacle_3"
    scenario_type: ConstructionObstacle
    town: Town06
    weather_id: 7
    length_m: 122.0
    turn_deg: 52.2
    trigger_at_m: 15.4
    params: {"direction": "right", "distance": "34", "speed": "51"}
    seed: 900021
  - id: "train_ConstructionObstacle_4"
    scenario_type: ConstructionObstacle
    town: Town06
    weather_id: 4
    length_m: 131.2
    turn_deg: 8.1
    trigger_at_m: 14.6
    params: {"direction": "right", "distance": "36", "speed": "62"}
    seed: 900022
  - id: "train_ConstructionObstacle_5"
    scenario_type: ConstructionObstacle
    town: Town04
    weather_id: 25
    length_m: 162.6
    turn_deg: 40.1
    trigger_at_m: 9.2
    params: {"direction": "right", "distance": "35", "speed": "35"}
    seed: 900023
  - id: "train_ConstructionObstacleTwoWays_0"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 8
    length_m: 99.2
    turn_deg: -2.2
    trigger_at_m: 13.5
    params: {"distance": "34", "frequency": {"from": "43", "to": "234"}}
    seed: 900024
  - id: "train_ConstructionObstacleTwoWays_1"
    scenario_type: ConstructionObstacleTwoWays
    town: Town11
    weather_id: 2
    length_m: 83.6
    turn_deg: 10.8
    trigger_at_m: 15.0
    params: {"distance": "38", "frequency": {"from": "41", "to": "222"}}
    seed: 900025
  - id: "train_ConstructionObstacleTwoWays_2"
    scenario_type: ConstructionObstacleTwoWays
    town: Town11
    weather_id: 26
    length_m: 88.4
    turn_deg: -7.2
    trigger_at_m: 17.3
    params: {"distance": "52", "frequency": {"from": "36", "to": "191"}}
    seed: 900026
  - id: "train_ConstructionObstacleTwoWays_3"
    scenario_type: ConstructionObstacleTwoWays
    town: Town11
    weather_id: 11
    length_m: 154.1
    turn_deg: -10.9
    trigger_at_m: 15.2
    params: {"distance": "33", "frequency": {"from": "71", "to": "232"}}
    seed: 900027
  - id: "train_ConstructionObstacleTwoWays_4"
    scenario_type: ConstructionObstacleTwoWays
    town: Town12
    weather_id: 17
    length_m: 96.6
    turn_deg: -12.4
    trigger_at_m: 13.2
    params: {"distance": "39", "frequency": {"from": "82", "to": "198"}}
    seed: 900028
  - id: "train_ConstructionObstacleTwoWays_5"
    scenario_type: ConstructionObstacleTwoWays
    town: Town11
    weather_id: 12
    length_m: 99.4
    turn_deg: 14.0
    trigger_at_m: 16.8
    params: {"distance": "33", "frequency": {"from": "66", "to": "182"}}
    seed: 900029
  - id: "train_ControlLoss_0"
    scenario_type: ControlLoss
    town: Town02
    weather_id: 3
    length_m: 79.9
    turn_deg: 92.1
    trigger_at_m: 12.2
    params: {}
    seed: 900030
  - id: "train_ControlLoss_1"
    scenario_type: ControlLoss
    town: Town11
    weather_id: 0
    length_m: 133.2
    turn_deg: -41.7
    trigger_at_m: 16.5
    params: {}
    seed: 900031
  - id: "train_ControlLoss_2"
    scenario_type: ControlLoss
    town: Town01
    weather_id: 0
    length_m: 92.9
    turn_deg: -0.9
    trigger_at_m: 8.3
    params: {}
    seed: 900032
  - id: "train_ControlLoss_3"
    scenario_type: ControlLoss
    town: Town10HD
    weather_id: 9
    length_m: 163.6
    turn_deg: -32.9
    trigger_at_m: 10.0
    params: {}
    seed: 900033
  - id: "train_ControlLoss_4"
    scenario_type: ControlLoss
    town: Town01
    weather_id: 3
    length_m: 88.2
    turn_deg: 98.9
    trigger_at_m: 12.2
    params: {}
    seed: 900034
  - id: "train_ControlLoss_5"
    scenario_type: ControlLoss
    town: Town10HD
    weather_id: 14
    length_m: 102.6
    turn_deg: 3.3
    trigger_at_m: 15.9
    params: {}
    seed: 900035
  - id: "train_CrossingBicycleFlow_0"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 0
    length_m: 62.5
    turn_deg: 99.3
    trigger_at_m: 7.6
    params: {"flow_speed": "11", "source_dist_interval": {"from": "14", "to": "19"}}
    seed: 900036
  - id: "train_CrossingBicycleFlow_1"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 5
    length_m: 65.5
    turn_deg: 100.5
    trigger_at_m: 6.0
    params: {"flow_speed": "9", "source_dist_interval": {"from": "15", "to": "30"}}
    seed: 900037
  - id: "train_CrossingBicycleFlow_2"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 11
    length_m: 90.2
    turn_deg: 89.5
    trigger_at_m: 6.9
    params: {"flow_speed": "11", "source_dist_interval": {"from": "9", "to": "36"}}
    seed: 900038
  - id: "train_CrossingBicycleFlow_3"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 24
    length_m: 88.1
    turn_deg: 78.7
    trigger_at_m: 8.7
    params: {"flow_speed": "7", "source_dist_interval": {"from": "10", "to": "26"}}
    seed: 900039
  - id: "train_CrossingBicycleFlow_4"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 8
    length_m: 79.5
    turn_deg: 93.3
    trigger_at_m: 5.6
    params: {"flow_speed": "10", "source_dist_interval": {"from": "18", "to": "34"}}
    seed: 900040
  - id: "train_CrossingBicycleFlow_5"
    scenario_type: CrossingBicycleFlow
    town: Town12
    weather_id: 2
    length_m: 77.8
    turn_deg: 90.4
    trigger_at_m: 9.2
    params: {"flow_speed": "11", "source_dist_interval": {"from": "11", "to": "20"}}
    seed: 900041
  - id: "train_DynamicObjectCrossing_0"
    scenario_type: DynamicObjectCrossing
    town: Town01
    weather_id: 10
    length_m: 115.9
    turn_deg: 17.0
    trigger_at_m: 9.2
    params: {"blocker_model": "static.prop.container", "crossing_angle": "13", "direction": "right", "distance": "45"}
    seed: 900042
  - id: "train_DynamicObjectCrossing_1"
    scenario_type: DynamicObjectCrossing
    town: Town01
    weather_id: 18
    length_m: 116.1
    turn_deg: -7.0
    trigger_at_m: 10.0
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "10", "direction": "right", "distance": "55"}
    seed: 900043
  - id: "train_DynamicObjectCrossing_2"
    scenario_type: DynamicObjectCrossing
    town: Town12
    weather_id: 4
    length_m: 123.5
    turn_deg: -8.5
    trigger_at_m: 14.0
    params: {"blocker_model": "static.prop.container", "crossing_angle": "2", "direction": "right", "distance": "41"}
    seed: 900044
  - id: "train_DynamicObjectCrossing_3"
    scenario_type: DynamicObjectCrossing
    town: Town15
    weather_id: 7
    length_m: 121.7
    turn_deg: -6.8
    trigger_at_m: 11.7
    params: {"blocker_model": "static.prop.container", "crossing_angle": "13", "direction": "right", "distance": "34"}
    seed: 900045
  - id: "train_DynamicObjectCrossing_4"
    scenario_type: DynamicObjectCrossing
    town: Town12
    weather_id: 10
    length_m: 126.9
    turn_deg: 12.5
    trigger_at_m: 13.4
    params: {"blocker_model": "static.prop.container", "crossing_angle": "10", "direction": "right", "distance": "37"}
    seed: 900046
  - id: "train_DynamicObjectCrossing_5"
    scenario_type: DynamicObjectCrossing
    town: Town15
    weather_id: 7
    length_m: 167.7
    turn_deg: -20.4
    trigger_at_m: 13.5
    params: {"blocker_model": "static.prop.advertisement", "crossing_angle": "12", "direction": "right", "distance": "58"}
    seed: 900047
  - id: "train_EnterActorFlow_0"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 14
    length_m: 92.3
    turn_deg: -83.7
    trigger_at_m: 5.6
    params: {"flow_speed": "22", "source_dist_interval": {"from": "27", "to": "36"}}
    seed: 900048
  - id: "train_EnterActorFlow_1"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 10
    length_m: 100.0
    turn_deg: 11.6
    trigger_at_m: 3.3
    params: {"flow_speed": "11", "source_dist_interval": {"from": "24", "to": "35"}}
    seed: 900049
  - id: "train_EnterActorFlow_2"
    scenario_type: EnterActorFlow
    town: Town13
    weather_id: 3
    length_m: 92.7
    turn_deg: 9.7
    trigger_at_m: 4.8
    params: {"flow_speed": "15", "source_dist_interval": {"from": "31", "to": "38"}}
    seed: 900050
  - id: "train_EnterActorFlow_3"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 24
    length_m: 99.2
    turn_deg: -3.3
    trigger_at_m: 6.7
    params: {"flow_speed": "17", "source_dist_interval": {"from": "25", "to": "43"}}
    seed: 900051
  - id: "train_EnterActorFlow_4"
    scenario_type: EnterActorFlow
    town: Town13
    weather_id: 2
    length_m: 78.3
    turn_deg: 95.0
    trigger_at_m: 6.1
    params: {"flow_speed": "11", "source_dist_interval": {"from": "25", "to": "28"}}
    seed: 900052
  - id: "train_EnterActorFlow_5"
    scenario_type: EnterActorFlow
    town: Town12
    weather_id: 16
    length_m: 83.6
    turn_deg: -5.4
    trigger_at_m: 4.3
    params: {"flow_speed": "17", "source_dist_interval": {"from": "22", "to": "36"}}
    seed: 900053
  - id: "train_HardBreakRoute_0"
    scenario_type: HardBreakRoute
    town: Town01
    weather_id: 17
    length_m: 137.7
    turn_deg: -47.7
    trigger_at_m: 10.8
    params: {}
    seed: 900054
  - id: "train_HardBreakRoute_1"
    scenario_type: HardBreakRoute
    town: Town10HD
    weather_id: 12
    length_m: 96.1
    turn_deg: 55.5
    trigger_at_m: 13.8
    params: {}
    seed: 900055
  - id: "train_HardBreakRoute_2"
    scenario_type: HardBreakRoute
    town: Town13
    weather_id: 16
    length_m: 174.1
    turn_deg: 70.8
    trigger_at_m: 14.7
    params: {}
    seed: 900056
  - id: "train_HardBreakRoute_3"
    scenario_type: HardBreakRoute
    town: Town01
    weather_id: 12
    length_m: 115.8
    turn_deg: 65.2
    trigger_at_m: 16.4
    params: {}
    seed: 900057
  - id: "train_HardBreakRoute_4"
    scenario_type: HardBreakRoute
    town: Town10HD
    weather_id: 3
    length_m: 165.7
    turn_deg: 69.0
    trigger_at_m: 16.0
    params: {}
    seed: 900058
  - id: "train_HardBreakRoute_5"
    scenario_type: HardBreakRoute
    town: Town03
    weather_id: 24
    length_m: 148.6
    turn_deg: -40.8
    trigger_at_m: 10.7
    params: {}
    seed: 900059
  - id: "train_HazardAtSideLane_0"
    scenario_type: HazardAtSideLane
    town: Town12
    weather_id: 7
    length_m: 152.2
    turn_deg: -33.8
    trigger_at_m: 15.3
    params: {"bicycle_drive_distance": "123", "bicycle_speed": "8", "distance": "35", "speed": "55"}
    seed: 900060
  - id: "train_HazardAtSideLane_1"
    scenario_type: HazardAtSideLane
    town: Town05
    weather_id: 21
    length_m: 190.4
    turn_deg: -3.1
    trigger_at_m: 14.1
    params: {"bicycle_drive_distance": "66", "bicycle_speed": "11", "distance": "48", "speed": "43"}
    seed: 900061
  - id: "train_HazardAtSideLane_2"
    scenario_type: HazardAtSideLane
    town: Town15
    weather_id: 18
    length_m: 135.9
    turn_deg: -0.6
    trigger_at_m: 9.3
    params: {"bicycle_drive_distance": "98", "bicycle_speed": "5", "distance": "37", "speed": "51"}
    seed: 900062
  - id: "train_HazardAtSideLane_3"
    scenario_type: HazardAtSideLane
    town: Town04
    weather_id: 1
    length_m: 97.3
    turn_deg: -13.3
    trigger_at_m: 11.3
    params: {"bicycle_drive_distance": "116", "bicycle_speed": "11", "distance": "35", "speed": "55"}
    seed: 900063
  - id: "train_HazardAtSideLane_4"
    scenario_type: HazardAtSideLane
    town: Town15
    weather_id: 15
    length_m: 160.1
    turn_deg: 63.6
    trigger_at_m: 17.9
    params: {"bicycle_drive_distance": "71", "bicycle_speed": "5", "distance": "47", "speed": "25"}
    seed: 900064
  - id: "train_HazardAtSideLane_5"
    scenario_type: HazardAtSideLane
    town: Town15
    weather_id: 8
    length_m: 156.6
    turn_deg: -37.8
    trigger_at_m: 16.7
    params: {"bicycle_drive_distance": "66", "bicycle_speed": "13", "distance": "55", "speed": "42"}
    seed: 900065
  - id: "train_HazardAtSideLaneTwoWays_0"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town05
    weather_id: 20
    length_m: 155.1
    turn_deg: -43.3
    trigger_at_m: 9.2
    params: {"bicycle_drive_distance": "136", "bicycle_speed": "13", "distance": "51", "frequency": "98"}
    seed: 900066
  - id: "train_HazardAtSideLaneTwoWays_1"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town03
    weather_id: 16
    length_m: 157.8
    turn_deg: -55.3
    trigger_at_m: 13.7
    params: {"bicycle_drive_distance": "80", "bicycle_speed": "13", "distance": "50", "frequency": "78"}
    seed: 900067
  - id: "train_HazardAtSideLaneTwoWays_2"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town04
    weather_id: 15
    length_m: 151.3
    turn_deg: 72.3
    trigger_at_m: 8.9
    params: {"bicycle_drive_distance": "129", "bicycle_speed": "8", "distance": "31", "frequency": "111"}
    seed: 900068
  - id: "train_HazardAtSideLaneTwoWays_3"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town03
    weather_id: 5
    length_m: 138.3
    turn_deg: -14.3
    trigger_at_m: 15.0
    params: {"bicycle_drive_distance": "89", "bicycle_speed": "9", "distance": "34", "frequency": "83"}
    seed: 900069
  - id: "train_HazardAtSideLaneTwoWays_4"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town03
    weather_id: 11
    length_m: 106.9
    turn_deg: -62.9
    trigger_at_m: 11.0
    params: {"bicycle_drive_distance": "128", "bicycle_speed": "8", "distance": "47", "frequency": "124"}
    seed: 900070
  - id: "train_HazardAtSideLaneTwoWays_5"
    scenario_type: HazardAtSideLaneTwoWays
    town: Town03
    weather_id: 6
    length_m: 147.0
    turn_deg: -41.9
    trigger_at_m: 13.0
    params: {"bicycle_drive_distance": "92", "bicycle_speed": "7", "distance": "41", "frequency": "82"}
    seed: 900071
  - id: "train_HighwayCutIn_0"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 7
    length_m: 82.7
    turn_deg: -11.7
    trigger_at_m: 9.8
    params: {}
    seed: 900072
  - id: "train_HighwayCutIn_1"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 4
    length_m: 162.8
    turn_deg: 2.4
    trigger_at_m: 6.0
    params: {}
    seed: 900073
  - id: "train_HighwayCutIn_2"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 19
    length_m: 80.0
    turn_deg: 6.2
    trigger_at_m: 3.0
    params: {}
    seed: 900074
  - id: "train_HighwayCutIn_3"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 13
    length_m: 163.6
    turn_deg: -7.6
    trigger_at_m: 11.5
    params: {}
    seed: 900075
  - id: "train_HighwayCutIn_4"
    scenario_type: HighwayCutIn
    town: Town12
    weather_id: 15
    length_m: 156.7
    turn_deg: 10.5
    trigger_at_m: 3.9
    params: {}
    seed: 900076
  - id: "train_HighwayCutIn_5"
    scenario_type: HighwayCutIn
    town: Town13
    weather_id: 16
    length_m: 123.2
    turn_deg: 12.1
    trigger_at_m: 5.1
    params: {}
    seed: 900077
  - id: "train_HighwayExit_0"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 25
    length_m: 101.8
    turn_deg: -42.4
    trigger_at_m: 4.4
    params: {"flow_speed": "19", "source_dist_interval": {"from": "15", "to": "33"}}
    seed: 900078
  - id: "train_HighwayExit_1"
    scenario_type: HighwayExit
    town: Town13
    weather_id: 10
    length_m: 99.6
    turn_deg: -15.8
    trigger_at_m: 4.4
    params: {"flow_speed": "9", "source_dist_interval": {"from": "12", "to": "53"}}
    seed: 900079
  - id: "train_HighwayExit_2"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 11
    length_m: 124.5
    turn_deg: -4.3
    trigger_at_m: 0.8
    params: {"flow_speed": "9", "source_dist_interval": {"from": "14", "to": "40"}}
    seed: 900080
  - id: "train_HighwayExit_3"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 1
    length_m: 95.2
    turn_deg: -67.2
    trigger_at_m: 1.2
    params: {"flow_speed": "15", "source_dist_interval": {"from": "23", "to": "55"}}
    seed: 900081
  - id: "train_HighwayExit_4"
    scenario_type: HighwayExit
    town: Town12
    weather_id: 2
    length_m: 195.6
    turn_deg: -44.9
    trigger_at_m: 0.8
    params: {"flow_speed": "10", "source_dist_interval": {"from": "9", "to": "36"}}
    seed: 900082
  - id: "train_HighwayExit_5"
    scenario_type: HighwayExit
    town: Town13
    weather_id: 24
    length_m: 130.8
    turn_deg: 17.9
    trigger_at_m: 1.3
    params: {"flow_speed": "13", "source_dist_interval": {"from": "12", "to": "34"}}
    seed: 900083
  - id: "train_InterurbanActorFlow_0"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 22
    length_m: 169.8
    turn_deg: 28.6
    trigger_at_m: 3.7
    params: {"flow_speed": "19", "source_dist_interval": {"from": "50", "to": "76"}}
    seed: 900084
  - id: "train_InterurbanActorFlow_1"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 24
    length_m: 96.3
    turn_deg: 42.5
    trigger_at_m: 8.3
    params: {"flow_speed": "17", "source_dist_interval": {"from": "62", "to": "79"}}
    seed: 900085
  - id: "train_InterurbanActorFlow_2"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 4
    length_m: 138.5
    turn_deg: 12.0
    trigger_at_m: 3.6
    params: {"flow_speed": "15", "source_dist_interval": {"from": "33", "to": "67"}}
    seed: 900086
  - id: "train_InterurbanActorFlow_3"
    scenario_type: InterurbanActorFlow
    town: Town12
    weather_id: 25
    length_m: 188.0
    turn_deg: 5.0
    trigger_at_m: 7.4
    params: {"flow_speed": "20", "source_dist_interval": {"from": "66", "to": "73"}}
    seed: 900087
  - id: "train_InterurbanActorFlow_4"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 12
    length_m: 91.3
    turn_deg: 49.5
    trigger_at_m: 7.7
    params: {"flow_speed": "18", "source_dist_interval": {"from": "63", "to": "121"}}
    seed: 900088
  - id: "train_InterurbanActorFlow_5"
    scenario_type: InterurbanActorFlow
    town: Town13
    weather_id: 1
    length_m: 85.6
    turn_deg: 28.7
    trigger_at_m: 9.7
    params: {"flow_speed": "13", "source_dist_interval": {"from": "39", "to": "94"}}
    seed: 900089
  - id: "train_InterurbanAdvancedActorFlow_0"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 1
    length_m: 120.3
    turn_deg: -15.4
    trigger_at_m: 5.0
    params: {"direction": "right", "flow_speed": "18", "source_dist_interval": {"from": "40", "to": "93"}}
    seed: 900090
  - id: "train_InterurbanAdvancedActorFlow_1"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 22
    length_m: 192.3
    turn_deg: -61.9
    trigger_at_m: 9.9
    params: {"direction": "right", "flow_speed": "20", "source_dist_interval": {"from": "43", "to": "90"}}
    seed: 900091
  - id: "train_InterurbanAdvancedActorFlow_2"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 12
    length_m: 110.2
    turn_deg: -27.7
    trigger_at_m: 4.8
    params: {"direction": "right", "flow_speed": "18", "source_dist_interval": {"from": "34", "to": "81"}}
    seed: 900092
  - id: "train_InterurbanAdvancedActorFlow_3"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 9
    length_m: 109.8
    turn_deg: -71.0
    trigger_at_m: 8.9
    params: {"direction": "right", "flow_speed": "21", "source_dist_interval": {"from": "38", "to": "114"}}
    seed: 900093
  - id: "train_InterurbanAdvancedActorFlow_4"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town12
    weather_id: 8
    length_m: 131.3
    turn_deg: -11.5
    trigger_at_m: 6.5
    params: {"direction": "right", "flow_speed": "18", "source_dist_interval": {"from": "31", "to": "105"}}
    seed: 900094
  - id: "train_InterurbanAdvancedActorFlow_5"
    scenario_type: InterurbanAdvancedActorFlow
    town: Town13
    weather_id: 15
    length_m: 170.0
    turn_deg: -14.9
    trigger_at_m: 6.9
    params: {"direction": "right", "flow_speed": "13", "source_dist_interval": {"from": "33", "to": "114"}}
    seed: 900095
  - id: "train_InvadingTurn_0"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 22
    length_m: 114.4
    turn_deg: 8.4
    trigger_at_m: 7.8
    params: {"distance": "68", "offset": "0.34"}
    seed: 900096
  - id: "train_InvadingTurn_1"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 14
    length_m: 94.8
    turn_deg: -12.7
    trigger_at_m: 12.6
    params: {"distance": "56", "offset": "0.24"}
    seed: 900097
  - id: "train_InvadingTurn_2"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 17
    length_m: 103.7
    turn_deg: 7.6
    trigger_at_m: 10.8
    params: {"distance": "64", "offset": "0.15"}
    seed: 900098
  - id: "train_InvadingTurn_3"
    scenario_type: InvadingTurn
    town: Town12
    weather_id: 12
    length_m: 90.4
    turn_deg: 10.7
    trigger_at_m: 15.7
    params: {"distance": "38", "offset": "0.41"}
    seed: 900099
  - id: "train_InvadingTurn_4"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 16
    length_m: 110.2
    turn_deg: -7.7
    trigger_at_m: 8.4
    params: {"distance": "47", "offset": "0.16"}
    seed: 900100
  - id: "train_InvadingTurn_5"
    scenario_type: InvadingTurn
    town: Town13
    weather_id: 3
    length_m: 121.1
    turn_deg: -0.4
    trigger_at_m: 11.6
    params: {"distance": "74", "offset": "0.38"}
    seed: 900101
  - id: "train_MergerIntoSlowTraffic_0"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 23
    length_m: 178.9
    turn_deg: -32.3
    trigger_at_m: 2.9
    params: {"flow_speed": "11", "source_dist_interval": {"from": "16", "to": "29"}}
    seed: 900102
  - id: "train_MergerIntoSlowTraffic_1"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 17
    length_m: 257.3
    turn_deg: -47.2
    trigger_at_m: 4.1
    params: {"flow_speed": "10", "source_dist_interval": {"from": "12", "to": "25"}}
    seed: 900103
  - id: "train_MergerIntoSlowTraffic_2"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 23
    length_m: 223.4
    turn_deg: -44.8
    trigger_at_m: 5.4
    params: {"flow_speed": "11", "source_dist_interval": {"from": "17", "to": "30"}}
    seed: 900104
  - id: "train_MergerIntoSlowTraffic_3"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 4
    length_m: 146.4
    turn_deg: -2.5
    trigger_at_m: 7.0
    params: {"flow_speed": "7", "source_dist_interval": {"from": "18", "to": "33"}}
    seed: 900105
  - id: "train_MergerIntoSlowTraffic_4"
    scenario_type: MergerIntoSlowTraffic
    town: Town13
    weather_id: 3
    length_m: 179.1
    turn_deg: -47.2
    trigger_at_m: 2.8
    params: {"flow_speed": "11", "source_dist_interval": {"from": "15", "to": "51"}}
    seed: 900106
  - id: "train_MergerIntoSlowTraffic_5"
    scenario_type: MergerIntoSlowTraffic
    town: Town12
    weather_id: 26
    length_m: 253.4
    turn_deg: -21.3
    trigger_at_m: 1.6
    params: {"flow_speed": "12", "source_dist_interval": {"from": "13", "to": "41"}}
    seed: 900107
  - id: "train_MergerIntoSlowTrafficV2_0"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town12
    weather_id: 1
    length_m: 172.6
    turn_deg: 6.4
    trigger_at_m: 0.4
    params: {"flow_speed": "12", "source_dist_interval": {"from": "14", "to": "37"}}
    seed: 900108
  - id: "train_MergerIntoSlowTrafficV2_1"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 18
    length_m: 129.5
    turn_deg: -11.8
    trigger_at_m: 1.2
    params: {"flow_speed": "10", "source_dist_interval": {"from": "15", "to": "34"}}
    seed: 900109
  - id: "train_MergerIntoSlowTrafficV2_2"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town12
    weather_id: 16
    length_m: 183.8
    turn_deg: -9.2
    trigger_at_m: 3.8
    params: {"flow_speed": "8", "source_dist_interval": {"from": "12", "to": "23"}}
    seed: 900110
  - id: "train_MergerIntoSlowTrafficV2_3"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town13
    weather_id: 10
    length_m: 105.4
    turn_deg: -11.3
    trigger_at_m: 1.5
    params: {"flow_speed": "11", "source_dist_interval": {"from": "12", "to": "38"}}
    seed: 900111
  - id: "train_MergerIntoSlowTrafficV2_4"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town06
    weather_id: 25
    length_m: 118.6
    turn_deg: 1.9
    trigger_at_m: 0.6
    params: {"flow_speed": "12", "source_dist_interval": {"from": "16", "to": "35"}}
    seed: 900112
  - id: "train_MergerIntoSlowTrafficV2_5"
    scenario_type: MergerIntoSlowTrafficV2
    town: Town12
    weather_id: 9
    length_m: 114.9
    turn_deg: -13.5
    trigger_at_m: 2.4
    params: {"flow_speed": "11", "source_dist_interval": {"from": "10", "to": "24"}}
    seed: 900113
  - id: "train_NonSignalizedJunctionLeftTurn_0"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town03
    weather_id: 4
    length_m: 93.2
    turn_deg: 94.5
    trigger_at_m: 5.9
    params: {"flow_speed": "13", "source_dist_interval": {"from": "27", "to": "29"}}
    seed: 900114
  - id: "train_NonSignalizedJunctionLeftTurn_1"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 15
    length_m: 78.6
    turn_deg: 89.4
    trigger_at_m: 2.2
    params: {"flow_speed": "10", "source_dist_interval": {"from": "11", "to": "24"}}
    seed: 900115
  - id: "train_NonSignalizedJunctionLeftTurn_2"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town03
    weather_id: 7
    length_m: 83.9
    turn_deg: 102.5
    trigger_at_m: 6.3
    params: {"flow_speed": "13", "source_dist_interval": {"from": "24", "to": "34"}}
    seed: 900116
  - id: "train_NonSignalizedJunctionLeftTurn_3"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town03
    weather_id: 16
    length_m: 84.2
    turn_deg: 110.6
    trigger_at_m: 1.3
    params: {"flow_speed": "7", "source_dist_interval": {"from": "12", "to": "35"}}
    seed: 900117
  - id: "train_NonSignalizedJunctionLeftTurn_4"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 8
    length_m: 85.4
    turn_deg: 101.1
    trigger_at_m: 5.8
    params: {"flow_speed": "9", "source_dist_interval": {"from": "18", "to": "32"}}
    seed: 900118
  - id: "train_NonSignalizedJunctionLeftTurn_5"
    scenario_type: NonSignalizedJunctionLeftTurn
    town: Town12
    weather_id: 7
    length_m: 68.3
    turn_deg: 94.0
    trigger_at_m: 3.6
    params: {"flow_speed": "12", "source_dist_interval": {"from": "22", "to": "30"}}
    seed: 900119
  - id: "train_NonSignalizedJunctionLeftTurnEnterFlow_0"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 16
    length_m: 98.6
    turn_deg: 82.1
    trigger_at_m: 3.6
    params: {"flow_speed": "10", "source_dist_interval": {"from": "14", "to": "31"}}
    seed: 900120
  - id: "train_NonSignalizedJunctionLeftTurnEnterFlow_1"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 2
    length_m: 74.2
    turn_deg: 86.8
    trigger_at_m: 9.5
    params: {"flow_speed": "8", "source_dist_interval": {"from": "20", "to": "33"}}
    seed: 900121
  - id: "train_NonSignalizedJunctionLeftTurnEnterFlow_2"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 20
    length_m: 80.7
    turn_deg: 103.0
    trigger_at_m: 7.8
    params: {"flow_speed": "12", "source_dist_interval": {"from": "23", "to": "27"}}
    seed: 900122
  - id: "train_NonSignalizedJunctionLeftTurnEnterFlow_3"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 21
    length_m: 60.4
    turn_deg: 86.9
    trigger_at_m: 7.2
    params: {"flow_speed": "12", "source_dist_interval": {"from": "13", "to": "30"}}
    seed: 900123
  - id: "train_NonSignalizedJunctionLeftTurnEnterFlow_4"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 2
    length_m: 101.5
    turn_deg: 77.3
    trigger_at_m: 8.8
    params: {"flow_speed": "6", "source_dist_interval": {"from": "23", "to": "30"}}
    seed: 900124
  - id: "train_NonSignalizedJunctionLeftTurnEnterFlow_5"
    scenario_type: NonSignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 15
    length_m: 78.8
    turn_deg: 77.3
    trigger_at_m: 9.9
    params: {"flow_speed": "9", "source_dist_interval": {"from": "22", "to": "28"}}
    seed: 900125
  - id: "train_NonSignalizedJunctionRightTurn_0"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 2
    length_m: 56.7
    turn_deg: -93.0
    trigger_at_m: 0.3
    params: {"flow_speed": "12", "source_dist_interval": {"from": "21", "to": "22"}}
    seed: 900126
  - id: "train_NonSignalizedJunctionRightTurn_1"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 25
    length_m: 75.6
    turn_deg: -83.8
    trigger_at_m: 5.6
    params: {"flow_speed": "10", "source_dist_interval": {"from": "16", "to": "30"}}
    seed: 900127
  - id: "train_NonSignalizedJunctionRightTurn_2"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town12
    weather_id: 22
    length_m: 61.5
    turn_deg: -91.2
    trigger_at_m: 6.0
    params: {"flow_speed": "7", "source_dist_interval": {"from": "16", "to": "21"}}
    seed: 900128
  - id: "train_NonSignalizedJunctionRightTurn_3"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 24
    length_m: 61.1
    turn_deg: -107.4
    trigger_at_m: 4.2
    params: {"flow_speed": "12", "source_dist_interval": {"from": "22", "to": "30"}}
    seed: 900129
  - id: "train_NonSignalizedJunctionRightTurn_4"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town13
    weather_id: 7
    length_m: 64.7
    turn_deg: -79.6
    trigger_at_m: 3.1
    params: {"flow_speed": "14", "source_dist_interval": {"from": "26", "to": "29"}}
    seed: 900130
  - id: "train_NonSignalizedJunctionRightTurn_5"
    scenario_type: NonSignalizedJunctionRightTurn
    town: Town12
    weather_id: 18
    length_m: 85.8
    turn_deg: -81.0
    trigger_at_m: 0.7
    params: {"flow_speed": "12", "source_dist_interval": {"from": "22", "to": "23"}}
    seed: 900131
  - id: "train_OppositeVehicleRunningRedLight_0"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 12
    length_m: 79.3
    turn_deg: 80.2
    trigger_at_m: 11.9
    params: {"direction": "right"}
    seed: 900132
  - id: "train_OppositeVehicleRunningRedLight_1"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town04
    weather_id: 11
    length_m: 88.8
    turn_deg: 14.1
    trigger_at_m: 3.5
    params: {"direction": "opposite"}
    seed: 900133
  - id: "train_OppositeVehicleRunningRedLight_2"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 18
    length_m: 97.5
    turn_deg: -87.4
    trigger_at_m: 12.2
    params: {"direction": "left"}
    seed: 900134
  - id: "train_OppositeVehicleRunningRedLight_3"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 11
    length_m: 57.6
    turn_deg: -77.6
    trigger_at_m: 12.1
    params: {"direction": "left"}
    seed: 900135
  - id: "train_OppositeVehicleRunningRedLight_4"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town12
    weather_id: 24
    length_m: 84.2
    turn_deg: -101.7
    trigger_at_m: 9.7
    params: {"direction": "left"}
    seed: 900136
  - id: "train_OppositeVehicleRunningRedLight_5"
    scenario_type: OppositeVehicleRunningRedLight
    town: Town04
    weather_id: 16
    length_m: 91.2
    turn_deg: 80.2
    trigger_at_m: 4.2
    params: {"direction": "opposite"}
    seed: 900137
  - id: "train_OppositeVehicleTakingPriority_0"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 8
    length_m: 94.2
    turn_deg: -104.5
    trigger_at_m: 6.8
    params: {"direction": "left"}
    seed: 900138
  - id: "train_OppositeVehicleTakingPriority_1"
    scenario_type: OppositeVehicleTakingPriority
    town: Town12
    weather_id: 4
    length_m: 91.3
    turn_deg: -76.1
    trigger_at_m: 7.7
    params: {"direction": "left"}
    seed: 900139
  - id: "train_OppositeVehicleTakingPriority_2"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 6
    length_m: 83.6
    turn_deg: 100.9
    trigger_at_m: 1.9
    params: {"direction": "left"}
    seed: 900140
  - id: "train_OppositeVehicleTakingPriority_3"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 24
    length_m: 67.7
    turn_deg: -99.1
    trigger_at_m: 6.9
    params: {"direction": "left"}
    seed: 900141
  - id: "train_OppositeVehicleTakingPriority_4"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 9
    length_m: 80.2
    turn_deg: -96.8
    trigger_at_m: 1.6
    params: {"direction": "right"}
    seed: 900142
  - id: "train_OppositeVehicleTakingPriority_5"
    scenario_type: OppositeVehicleTakingPriority
    town: Town13
    weather_id: 1
    length_m: 74.0
    turn_deg: 81.5
    trigger_at_m: 2.6
    params: {"direction": "right"}
    seed: 900143
  - id: "train_ParkedObstacle_0"
    scenario_type: ParkedObstacle
    town: Town15
    weather_id: 9
    length_m: 177.6
    turn_deg: 0.6
    trigger_at_m: 13.7
    params: {"direction": "right", "distance": "37", "speed": "66"}
    seed: 900144
  - id: "train_ParkedObstacle_1"
    scenario_type: ParkedObstacle
    town: Town05
    weather_id: 20
    length_m: 146.0
    turn_deg: 68.6
    trigger_at_m: 12.3
    params: {"direction": "right", "distance": "50", "speed": "70"}
    seed: 900145
  - id: "train_ParkedObstacle_2"
    scenario_type: ParkedObstacle
    town: Town06
    weather_id: 12
    length_m: 170.3
    turn_deg: 47.9
    trigger_at_m: 12.8
    params: {"direction": "right", "distance": "31", "speed": "38"}
    seed: 900146
  - id: "train_ParkedObstacle_3"
    scenario_type: ParkedObstacle
    town: Town15
    weather_id: 0
    length_m: 101.8
    turn_deg: -14.0
    trigger_at_m: 13.5
    params: {"direction": "right", "distance": "49", "speed": "47"}
    seed: 900147
  - id: "train_ParkedObstacle_4"
    scenario_type: ParkedObstacle
    town: Town06
    weather_id: 19
    length_m: 102.3
    turn_deg: 3.0
    trigger_at_m: 8.2
    params: {"direction": "right", "distance": "48", "speed": "50"}
    seed: 900148
  - id: "train_ParkedObstacle_5"
    scenario_type: ParkedObstacle
    town: Town06
    weather_id: 19
    length_m: 145.8
    turn_deg: 47.6
    trigger_at_m: 9.1
    params: {"direction": "right", "distance": "43", "speed": "31"}
    seed: 900149
  - id: "train_ParkedObstacleTwoWays_0"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 0
    length_m: 100.2
    turn_deg: -50.1
    trigger_at_m: 11.5
    params: {"distance": "33", "frequency": {"from": "59", "to": "82"}}
    seed: 900150
  - id: "train_ParkedObstacleTwoWays_1"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 8
    length_m: 77.0
    turn_deg: 12.9
    trigger_at_m: 13.5
    params: {"distance": "33", "frequency": {"from": "67", "to": "122"}}
    seed: 900151
  - id: "train_ParkedObstacleTwoWays_2"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 4
    length_m: 78.8
    turn_deg: -40.3
    trigger_at_m: 13.2
    params: {"distance": "52", "frequency": {"from": "64", "to": "111"}}
    seed: 900152
  - id: "train_ParkedObstacleTwoWays_3"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 17
    length_m: 88.9
    turn_deg: 0.0
    trigger_at_m: 12.6
    params: {"distance": "47", "frequency": {"from": "30", "to": "82"}}
    seed: 900153
  - id: "train_ParkedObstacleTwoWays_4"
    scenario_type: ParkedObstacleTwoWays
    town: Town11
    weather_id: 5
    length_m: 123.8
    turn_deg: -23.9
    trigger_at_m: 15.2
    params: {"distance": "32", "frequency": {"from": "60", "to": "130"}}
    seed: 900154
  - id: "train_ParkedObstacleTwoWays_5"
    scenario_type: ParkedObstacleTwoWays
    town: Town13
    weather_id: 11
    length_m: 113.3
    turn_deg: 11.2
    trigger_at_m: 11.5
    params: {"distance": "48", "frequency": {"from": "53", "to": "136"}}
    seed: 900155
  - id: "train_ParkingCrossingPedestrian_0"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 11
    length_m: 95.7
    turn_deg: 69.6
    trigger_at_m: 9.3
    params: {"crossing_angle": "13", "direction": "right", "distance": "33"}
    seed: 900156
  - id: "train_ParkingCrossingPedestrian_1"
    scenario_type: ParkingCrossingPedestrian
    town: Town02
    weather_id: 21
    length_m: 145.5
    turn_deg: 45.6
    trigger_at_m: 12.2
    params: {"crossing_angle": "11", "direction": "right", "distance": "50"}
    seed: 900157
  - id: "train_ParkingCrossingPedestrian_2"
    scenario_type: ParkingCrossingPedestrian
    town: Town13
    weather_id: 8
    length_m: 160.7
    turn_deg: 9.6
    trigger_at_m: 9.4
    params: {"crossing_angle": "3", "direction": "right", "distance": "50"}
    seed: 900158
  - id: "train_ParkingCrossingPedestrian_3"
    scenario_type: ParkingCrossingPedestrian
    town: Town02
    weather_id: 24
    length_m: 83.4
    turn_deg: 63.5
    trigger_at_m: 14.4
    params: {"crossing_angle": "3", "direction": "right", "distance": "30"}
    seed: 900159
  - id: "train_ParkingCrossingPedestrian_4"
    scenario_type: ParkingCrossingPedestrian
    town: Town12
    weather_id: 13
    length_m: 153.9
    turn_deg: 54.4
    trigger_at_m: 17.3
    params: {"crossing_angle": "9", "direction": "right", "distance": "53"}
    seed: 900160
  - id: "train_ParkingCrossingPedestrian_5"
    scenario_type: ParkingCrossingPedestrian
    town: Town02
    weather_id: 7
    length_m: 137.0
    turn_deg: 58.8
    trigger_at_m: 10.8
    params: {"crossing_angle": "0", "direction": "right", "distance": "54"}
    seed: 900161
  - id: "train_ParkingCutIn_0"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 9
    length_m: 167.8
    turn_deg: 2.8
    trigger_at_m: 10.3
    params: {"direction": "right"}
    seed: 900162
  - id: "train_ParkingCutIn_1"
    scenario_type: ParkingCutIn
    town: Town05
    weather_id: 16
    length_m: 108.2
    turn_deg: 76.0
    trigger_at_m: 13.9
    params: {"direction": "left"}
    seed: 900163
  - id: "train_ParkingCutIn_2"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 25
    length_m: 114.2
    turn_deg: 3.4
    trigger_at_m: 13.4
    params: {"direction": "left"}
    seed: 900164
  - id: "train_ParkingCutIn_3"
    scenario_type: ParkingCutIn
    town: Town05
    weather_id: 6
    length_m: 132.5
    turn_deg: 7.5
    trigger_at_m: 11.1
    params: {"direction": "left"}
    seed: 900165
  - id: "train_ParkingCutIn_4"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 16
    length_m: 150.1
    turn_deg: 75.3
    trigger_at_m: 13.3
    params: {"direction": "left"}
    seed: 900166
  - id: "train_ParkingCutIn_5"
    scenario_type: ParkingCutIn
    town: Town12
    weather_id: 8
    length_m: 151.4
    turn_deg: 93.2
    trigger_at_m: 10.9
    params: {"direction": "right"}
    seed: 900167
  - id: "train_ParkingExit_0"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 16
    length_m: 146.9
    turn_deg: -56.7
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "8", "direction": "right", "front_vehicle_distance": "10"}
    seed: 900168
  - id: "train_ParkingExit_1"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 19
    length_m: 126.7
    turn_deg: 79.1
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "10", "direction": "right", "front_vehicle_distance": "10"}
    seed: 900169
  - id: "train_ParkingExit_2"
    scenario_type: ParkingExit
    town: Town12
    weather_id: 26
    length_m: 168.7
    turn_deg: 77.6
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "11", "direction": "right", "front_vehicle_distance": "10"}
    seed: 900170
  - id: "train_ParkingExit_3"
    scenario_type: ParkingExit
    town: Town03
    weather_id: 11
    length_m: 139.6
    turn_deg: 64.9
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "8", "direction": "right", "front_vehicle_distance": "7"}
    seed: 900171
  - id: "train_ParkingExit_4"
    scenario_type: ParkingExit
    town: Town03
    weather_id: 11
    length_m: 114.3
    turn_deg: -7.4
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "10", "direction": "right", "front_vehicle_distance": "8"}
    seed: 900172
  - id: "train_ParkingExit_5"
    scenario_type: ParkingExit
    town: Town13
    weather_id: 22
    length_m: 116.8
    turn_deg: -43.8
    trigger_at_m: 0.0
    params: {"behind_vehicle_distance": "11", "direction": "right", "front_vehicle_distance": "9"}
    seed: 900173
  - id: "train_PedestrianCrossing_0"
    scenario_type: PedestrianCrossing
    town: Town04
    weather_id: 18
    length_m: 58.6
    turn_deg: -117.0
    trigger_at_m: 6.5
    params: {}
    seed: 900174
  - id: "train_PedestrianCrossing_1"
    scenario_type: PedestrianCrossing
    town: Town11
    weather_id: 5
    length_m: 85.4
    turn_deg: -12.9
    trigger_at_m: 5.4
    params: {}
    seed: 900175
  - id: "train_PedestrianCrossing_2"
    scenario_type: PedestrianCrossing
    town: Town11
    weather_id: 1
    length_m: 106.1
    turn_deg: 5.8
    trigger_at_m: 4.7
    params: {}
    seed: 900176
  - id: "train_PedestrianCrossing_3"
    scenario_type: PedestrianCrossing
    town: Town11
    weather_id: 22
    length_m: 68.0
    turn_deg: 9.3
    trigger_at_m: 6.5
    params: {}
    seed: 900177
  - id: "train_PedestrianCrossing_4"
    scenario_type: PedestrianCrossing
    town: Town04
    weather_id: 12
    length_m: 91.8
    turn_deg: -74.7
    trigger_at_m: 9.9
    params: {}
    seed: 900178
  - id: "train_PedestrianCrossing_5"
    scenario_type: PedestrianCrossing
    town: Town04
    weather_id: 18
    length_m: 91.2
    turn_deg: -80.4
    trigger_at_m: 4.1
    params: {}
    seed: 900179
  - id: "train_SequentialLaneChange_0"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 22
    length_m: 105.1
    turn_deg: -8.1
    trigger_at_m: 0.0
    params: {}
    seed: 900180
  - id: "train_SequentialLaneChange_1"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 14
    length_m: 135.4
    turn_deg: -5.4
    trigger_at_m: 0.0
    params: {}
    seed: 900181
  - id: "train_SequentialLaneChange_2"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 23
    length_m: 128.5
    turn_deg: -15.0
    trigger_at_m: 0.0
    params: {}
    seed: 900182
  - id: "train_SequentialLaneChange_3"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 19
    length_m: 102.0
    turn_deg: -1.2
    trigger_at_m: 0.0
    params: {}
    seed: 900183
  - id: "train_SequentialLaneChange_4"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 21
    length_m: 105.2
    turn_deg: 6.6
    trigger_at_m: 0.0
    params: {}
    seed: 900184
  - id: "train_SequentialLaneChange_5"
    scenario_type: SequentialLaneChange
    town: Town12
    weather_id: 7
    length_m: 152.0
    turn_deg: -14.5
    trigger_at_m: 0.0
    params: {}
    seed: 900185
  - id: "train_SignalizedJunctionLeftTurn_0"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 11
    length_m: 71.5
    turn_deg: 97.5
    trigger_at_m: 9.5
    params: {"flow_speed": "10", "source_dist_interval": {"from": "13", "to": "21"}}
    seed: 900186
  - id: "train_SignalizedJunctionLeftTurn_1"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 2
    length_m: 96.8
    turn_deg: 96.0
    trigger_at_m: 4.4
    params: {"flow_speed": "8", "source_dist_interval": {"from": "17", "to": "19"}}
    seed: 900187
  - id: "train_SignalizedJunctionLeftTurn_2"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 11
    length_m: 54.3
    turn_deg: 91.5
    trigger_at_m: 2.8
    params: {"flow_speed": "11", "source_dist_interval": {"from": "17", "to": "19"}}
    seed: 900188
  - id: "train_SignalizedJunctionLeftTurn_3"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 25
    length_m: 96.8
    turn_deg: 91.5
    trigger_at_m: 9.6
    params: {"flow_speed": "10", "source_dist_interval": {"from": "17", "to": "35"}}
    seed: 900189
  - id: "train_SignalizedJunctionLeftTurn_4"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 11
    length_m: 54.5
    turn_deg: 78.3
    trigger_at_m: 10.8
    params: {"flow_speed": "10", "source_dist_interval": {"from": "28", "to": "34"}}
    seed: 900190
  - id: "train_SignalizedJunctionLeftTurn_5"
    scenario_type: SignalizedJunctionLeftTurn
    town: Town12
    weather_id: 7
    length_m: 93.3
    turn_deg: 78.2
    trigger_at_m: 8.2
    params: {"flow_speed": "13", "source_dist_interval": {"from": "20", "to": "27"}}
    seed: 900191
  - id: "train_SignalizedJunctionLeftTurnEnterFlow_0"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town04
    weather_id: 22
    length_m: 72.7
    turn_deg: 127.1
    trigger_at_m: 9.8
    params: {"flow_speed": "6", "source_dist_interval": {"from": "17", "to": "23"}}
    seed: 900192
  - id: "train_SignalizedJunctionLeftTurnEnterFlow_1"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town15
    weather_id: 7
    length_m: 101.1
    turn_deg: 99.9
    trigger_at_m: 3.4
    params: {"flow_speed": "12", "source_dist_interval": {"from": "21", "to": "31"}}
    seed: 900193
  - id: "train_SignalizedJunctionLeftTurnEnterFlow_2"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 18
    length_m: 85.5
    turn_deg: 118.4
    trigger_at_m: 4.9
    params: {"flow_speed": "7", "source_dist_interval": {"from": "15", "to": "35"}}
    seed: 900194
  - id: "train_SignalizedJunctionLeftTurnEnterFlow_3"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town12
    weather_id: 2
    length_m: 80.3
    turn_deg: 108.3
    trigger_at_m: 7.6
    params: {"flow_speed": "8", "source_dist_interval": {"from": "20", "to": "34"}}
    seed: 900195
  - id: "train_SignalizedJunctionLeftTurnEnterFlow_4"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town15
    weather_id: 23
    length_m: 96.8
    turn_deg: 92.7
    trigger_at_m: 3.3
    params: {"flow_speed": "6", "source_dist_interval": {"from": "14", "to": "19"}}
    seed: 900196
  - id: "train_SignalizedJunctionLeftTurnEnterFlow_5"
    scenario_type: SignalizedJunctionLeftTurnEnterFlow
    town: Town15
    weather_id: 2
    length_m: 92.5
    turn_deg: 119.3
    trigger_at_m: 4.3
    params: {"flow_speed": "10", "source_dist_interval": {"from": "21", "to": "29"}}
    seed: 900197
  - id: "train_SignalizedJunctionRightTurn_0"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 17
    length_m: 54.3
    turn_deg: -84.1
    trigger_at_m: 10.5
    params: {"flow_speed": "13", "source_dist_interval": {"from": "18", "to": "46"}}
    seed: 900198
  - id: "train_SignalizedJunctionRightTurn_1"
    scenario_type: SignalizedJunctionRightTurn
    town: Town12
    weather_id: 11
    length_m: 75.0
    turn_deg: -82.1
    trigger_at_m: 3.9
    params: {"flow_speed": "8", "source_dist_interval": {"from": "24", "to": "28"}}
    seed: 900199
  - id: "train_SignalizedJunctionRightTurn_2"
    scenario_type: SignalizedJunctionRightTurn
    town: Town05
    weather_id: 0
    length_m: 47.8
    turn_deg: -89.1
    trigger_at_m: 4.7
    params: {"flow_speed": "8", "source_dist_interval": {"from": "18", "to": "24"}}
    seed: 900200
  - id: "train_SignalizedJunctionRightTurn_3"
    scenario_type: SignalizedJunctionRightTurn
    town: Town15
    weather_id: 23
    length_m: 91.3
    turn_deg: -73.2
    trigger_at_m: 6.5
    params: {"flow_speed": "15", "source_dist_interval": {"from": "24", "to": "29"}}
    seed: 900201
  - id: "train_SignalizedJunctionRightTurn_4"
    scenario_type: SignalizedJunctionRightTurn
    town: Town12
    weather_id: 2
    length_m: 92.6
    turn_deg: -104.4
    trigger_at_m: 10.6
    params: {"flow_speed": "8", "source_dist_interval": {"from": "22", "to": "24"}}
    seed: 900202
  - id: "train_SignalizedJunctionRightTurn_5"
    scenario_type: SignalizedJunctionRightTurn
    town: Town15
    weather_id: 18
    length_m: 69.3
    turn_deg: -105.3
    trigger_at_m: 4.7
    params: {"flow_speed": "13", "source_dist_interval": {"from": "28", "to": "29"}}
    seed: 900203
  - id: "train_StaticCutIn_0"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 14
    length_m: 162.3
    turn_deg: -151.6
    trigger_at_m: 13.8
    params: {"direction": "right", "distance": "53"}
    seed: 900204
  - id: "train_StaticCutIn_1"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 12
    length_m: 114.6
    turn_deg: -161.2
    trigger_at_m: 9.9
    params: {"direction": "right", "distance": "55"}
    seed: 900205
  - id: "train_StaticCutIn_2"
    scenario_type: StaticCutIn
    town: Town15
    weather_id: 13
    length_m: 141.7
    turn_deg: 4.4
    trigger_at_m: 14.7
    params: {"direction": "right", "distance": "31"}
    seed: 900206
  - id: "train_StaticCutIn_3"
    scenario_type: StaticCutIn
    town: Town15
    weather_id: 19
    length_m: 143.8
    turn_deg: 12.4
    trigger_at_m: 9.6
    params: {"direction": "right", "distance": "34"}
    seed: 900207
  - id: "train_StaticCutIn_4"
    scenario_type: StaticCutIn
    town: Town12
    weather_id: 5
    length_m: 159.2
    turn_deg: -159.0
    trigger_at_m: 17.6
    params: {"direction": "right", "distance": "46"}
    seed: 900208
  - id: "train_StaticCutIn_5"
    scenario_type: StaticCutIn
    town: Town06
    weather_id: 4
    length_m: 138.8
    turn_deg: 50.5
    trigger_at_m: 7.7
    params: {"direction": "right", "distance": "36"}
    seed: 900209
  - id: "train_T_Junction_0"
    scenario_type: T_Junction
    town: Town02
    weather_id: 19
    length_m: 138.5
    turn_deg: 92.2
    trigger_at_m: 19.7
    params: {}
    seed: 900210
  - id: "train_T_Junction_1"
    scenario_type: T_Junction
    town: Town02
    weather_id: 20
    length_m: 193.0
    turn_deg: 97.7
    trigger_at_m: 28.9
    params: {}
    seed: 900211
  - id: "train_T_Junction_2"
    scenario_type: T_Junction
    town: Town04
    weather_id: 26
    length_m: 82.0
    turn_deg: -37.7
    trigger_at_m: 19.7
    params: {}
    seed: 900212
  - id: "train_T_Junction_3"
    scenario_type: T_Junction
    town: Town07
    weather_id: 14
    length_m: 161.3
    turn_deg: -79.1
    trigger_at_m: 28.4
    params: {}
    seed: 900213
  - id: "train_T_Junction_4"
    scenario_type: T_Junction
    town: Town07
    weather_id: 13
    length_m: 133.2
    turn_deg: -85.2
    trigger_at_m: 15.7
    params: {}
    seed: 900214
  - id: "train_T_Junction_5"
    scenario_type: T_Junction
    town: Town04
    weather_id: 10
    length_m: 58.9
    turn_deg: -54.8
    trigger_at_m: 24.8
    params: {}
    seed: 900215
  - id: "train_VanillaNonSignalizedTurn_0"
    scenario_type: VanillaNonSignalizedTurn
    town: Town13
    weather_id: 18
    length_m: 75.2
    turn_deg: -84.4
    trigger_at_m: 4.3
    params: {}
    seed: 900216
  - id: "train_VanillaNonSignalizedTurn_1"
    scenario_type: VanillaNonSignalizedTurn
    town: Town13
    weather_id: 9
    length_m: 49.2
    turn_deg: -77.1
    trigger_at_m: 3.5
    params: {}
    seed: 900217
  - id: "train_VanillaNonSignalizedTurn_2"
    scenario_type: VanillaNonSignalizedTurn
    town: Town13
    weather_id: 26
    length_m: 54.3
    turn_deg: -100.0
    trigger_at_m: 4.7
    params: {}
    seed: 900218
  - id: "train_VanillaNonSignalizedTurn_3"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 8
    length_m: 59.0
    turn_deg: -72.7
    trigger_at_m: 3.2
    params: {}
    seed: 900219
  - id: "train_VanillaNonSignalizedTurn_4"
    scenario_type: VanillaNonSignalizedTurn
    town: Town13
    weather_id: 20
    length_m: 61.3
    turn_deg: -75.5
    trigger_at_m: 4.5
    params: {}
    seed: 900220
  - id: "train_VanillaNonSignalizedTurn_5"
    scenario_type: VanillaNonSignalizedTurn
    town: Town12
    weather_id: 25
    length_m: 63.4
    turn_deg: -103.1
    trigger_at_m: 4.1
    params: {}
    seed: 900221
  - id: "train_VanillaNonSignalizedTurnEncounterStopsign_0"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 24
    length_m: 68.6
    turn_deg: 75.3
    trigger_at_m: 3.8
    params: {}
    seed: 900222
  - id: "train_VanillaNonSignalizedTurnEncounterStopsign_1"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 20
    length_m: 49.7
    turn_deg: 80.7
    trigger_at_m: 4.7
    params: {}
    seed: 900223
  - id: "train_VanillaNonSignalizedTurnEncounterStopsign_2"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 17
    length_m: 42.1
    turn_deg: 92.1
    trigger_at_m: 3.1
    params: {}
    seed: 900224
  - id: "train_VanillaNonSignalizedTurnEncounterStopsign_3"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 10
    length_m: 57.3
    turn_deg: 89.3
    trigger_at_m: 4.4
    params: {}
    seed: 900225
  - id: "train_VanillaNonSignalizedTurnEncounterStopsign_4"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town12
    weather_id: 12
    length_m: 49.0
    turn_deg: 94.8
    trigger_at_m: 3.0
    params: {}
    seed: 900226
  - id: "train_VanillaNonSignalizedTurnEncounterStopsign_5"
    scenario_type: VanillaNonSignalizedTurnEncounterStopsign
    town: Town13
    weather_id: 3
    length_m: 75.3
    turn_deg: 92.7
    trigger_at_m: 4.8
    params: {}
    seed: 900227
  - id: "train_VanillaSignalizedTurnEncounterGreenLight_0"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 1
    length_m: 63.0
    turn_deg: 84.6
    trigger_at_m: 4.9
    params: {}
    seed: 900228
  - id: "train_VanillaSignalizedTurnEncounterGreenLight_1"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 4
    length_m: 64.3
    turn_deg: 77.3
    trigger_at_m: 4.6
    params: {}
    seed: 900229
  - id: "train_VanillaSignalizedTurnEncounterGreenLight_2"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town12
    weather_id: 24
    length_m: 41.9
    turn_deg: 83.7
    trigger_at_m: 5.1
    params: {}
    seed: 900230
  - id: "train_VanillaSignalizedTurnEncounterGreenLight_3"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 8
    length_m: 40.0
    turn_deg: 99.7
    trigger_at_m: 3.1
    params: {}
    seed: 900231
  - id: "train_VanillaSignalizedTurnEncounterGreenLight_4"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 18
    length_m: 53.2
    turn_deg: -76.5
    trigger_at_m: 3.1
    params: {}
    seed: 900232
  - id: "train_VanillaSignalizedTurnEncounterGreenLight_5"
    scenario_type: VanillaSignalizedTurnEncounterGreenLight
    town: Town07
    weather_id: 13
    length_m: 64.1
    turn_deg: 88.9
    trigger_at_m: 4.1
    params: {}
    seed: 900233
  - id: "train_VanillaSignalizedTurnEncounterRedLight_0"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 14
    length_m: 58.2
    turn_deg: -79.2
    trigger_at_m: 4.6
    params: {}
    seed: 900234
  - id: "train_VanillaSignalizedTurnEncounterRedLight_1"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 14
    length_m: 41.0
    turn_deg: -91.1
    trigger_at_m: 3.5
    params: {}
    seed: 900235
  - id: "train_VanillaSignalizedTurnEncounterRedLight_2"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 10
    length_m: 74.5
    turn_deg: -91.8
    trigger_at_m: 3.4
    params: {}
    seed: 900236
  - id: "train_VanillaSignalizedTurnEncounterRedLight_3"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town12
    weather_id: 23
    length_m: 70.4
    turn_deg: 89.8
    trigger_at_m: 3.5
    params: {}
    seed: 900237
  - id: "train_VanillaSignalizedTurnEncounterRedLight_4"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 25
    length_m: 74.3
    turn_deg: -80.1
    trigger_at_m: 3.8
    params: {}
    seed: 900238
  - id: "train_VanillaSignalizedTurnEncounterRedLight_5"
    scenario_type: VanillaSignalizedTurnEncounterRedLight
    town: Town13
    weather_id: 6
    length_m: 66.3
    turn_deg: 103.4
    trigger_at_m: 4.1
    params: {}
    seed: 900239
  - id: "train_VehicleOpensDoorTwoWays_0"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town11
    weather_id: 25
    length_m: 167.3
    turn_deg: 2.4
    trigger_at_m: 11.9
    params: {"distance": "62", "frequency": {"from": "31", "to": "72"}}
    seed: 900240
  - id: "train_VehicleOpensDoorTwoWays_1"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town11
    weather_id: 14
    length_m: 164.2
    turn_deg: -4.3
    trigger_at_m: 10.0
    params: {"distance": "51", "frequency": {"from": "31", "to": "91"}}
    seed: 900241
  - id: "train_VehicleOpensDoorTwoWays_2"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 21
    length_m: 129.8
    turn_deg: -9.1
    trigger_at_m: 8.2
    params: {"distance": "34", "frequency": {"from": "32", "to": "92"}}
    seed: 900242
  - id: "train_VehicleOpensDoorTwoWays_3"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 23
    length_m: 99.1
    turn_deg: 0.1
    trigger_at_m: 9.0
    params: {"distance": "67", "frequency": {"from": "37", "to": "86"}}
    seed: 900243
  - id: "train_VehicleOpensDoorTwoWays_4"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 3
    length_m: 103.1
    turn_deg: -1.5
    trigger_at_m: 9.2
    params: {"distance": "48", "frequency": {"from": "29", "to": "72"}}
    seed: 900244
  - id: "train_VehicleOpensDoorTwoWays_5"
    scenario_type: VehicleOpensDoorTwoWays
    town: Town13
    weather_id: 0
    length_m: 109.3
    turn_deg: -28.5
    trigger_at_m: 12.6
    params: {"distance": "40", "frequency": {"from": "34", "to": "70"}}
    seed: 900245
  - id: "train_VehicleTurningRoute_0"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 5
    length_m: 84.0
    turn_deg: -90.5
    trigger_at_m: 8.8
    params: {}
    seed: 900246
  - id: "train_VehicleTurningRoute_1"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 23
    length_m: 77.1
    turn_deg: -92.6
    trigger_at_m: 5.2
    params: {}
    seed: 900247
  - id: "train_VehicleTurningRoute_2"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 24
    length_m: 86.9
    turn_deg: 81.5
    trigger_at_m: 7.9
    params: {}
    seed: 900248
  - id: "train_VehicleTurningRoute_3"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 25
    length_m: 89.5
    turn_deg: 84.3
    trigger_at_m: 2.5
    params: {}
    seed: 900249
  - id: "train_VehicleTurningRoute_4"
    scenario_type: VehicleTurningRoute
    town: Town13
    weather_id: 15
    length_m: 50.4
    turn_deg: 68.8
    trigger_at_m: 2.8
    params: {}
    seed: 900250
  - id: "train_VehicleTurningRoute_5"
    scenario_type: VehicleTurningRoute
    town: Town12
    weather_id: 4
    length_m: 79.8
    turn_deg: -84.0
    trigger_at_m: 9.4
    params: {}
    seed: 900251
  - id: "train_VehicleTurningRoutePedestrian_0"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 2
    length_m: 92.3
    turn_deg: -73.1
    trigger_at_m: 9.2
    params: {}
    seed: 900252
  - id: "train_VehicleTurningRoutePedestrian_1"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 14
    length_m: 59.1
    turn_deg: -63.0
    trigger_at_m: 7.3
    params: {}
    seed: 900253
  - id: "train_VehicleTurningRoutePedestrian_2"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 6
    length_m: 57.2
    turn_deg: 94.5
    trigger_at_m: 9.8
    params: {}
    seed: 900254
  - id: "train_VehicleTurningRoutePedestrian_3"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town12
    weather_id: 26
    length_m: 63.7
    turn_deg: -90.1
    trigger_at_m: 4.6
    params: {}
    seed: 900255
  - id: "train_VehicleTurningRoutePedestrian_4"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 20
    length_m: 87.6
    turn_deg: 76.4
    trigger_at_m: 6.5
    params: {}
    seed: 900256
  - id: "train_VehicleTurningRoutePedestrian_5"
    scenario_type: VehicleTurningRoutePedestrian
    town: Town13
    weather_id: 20
    length_m: 69.5
    turn_deg: 95.1
    trigger_at_m: 5.7
    params: {}
    seed: 900257
  - id: "train_YieldToEmergencyVehicle_0"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 23
    length_m: 124.6
    turn_deg: -8.9
    trigger_at_m: 10.4
    params: {"distance": "21"}
    seed: 900258
  - id: "train_YieldToEmergencyVehicle_1"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 20
    length_m: 112.6
    turn_deg: -13.0
    trigger_at_m: 10.2
    params: {"distance": "22"}
    seed: 900259
  - id: "train_YieldToEmergencyVehicle_2"
    scenario_type: YieldToEmergencyVehicle
    town: Town13
    weather_id: 21
    length_m: 81.5
    turn_deg: -11.0
    trigger_at_m: 9.1
    params: {"distance": "36"}
    seed: 900260
  - id: "train_YieldToEmergencyVehicle_3"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 19
    length_m: 92.5
    turn_deg: -6.3
    trigger_at_m: 10.8
    params: {"distance": "35"}
    seed: 900261
  - id: "train_YieldToEmergencyVehicle_4"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 20
    length_m: 80.6
    turn_deg: 9.1
    trigger_at_m: 11.9
    params: {"distance": "32"}
    seed: 900262
  - id: "train_YieldToEmergencyVehicle_5"
    scenario_type: YieldToEmergencyVehicle
    town: Town03
    weather_id: 19
    length_m: 121.2
    turn_deg: 15.5
    trigger_at_m: 11.4
    params: {"distance": "22"}
    seed: 900263
