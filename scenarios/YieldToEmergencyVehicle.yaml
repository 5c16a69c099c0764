type: YieldToEmergencyVehicle
summary: >
  An emergency vehicle with its lights on comes up behind the ego on a multi-lane road; the ego
  must change lane to let it pass.
road: {template: road, lanes: 2, opposite_lanes: 1, speed_limit: 13.9, curve: route}
background: {activity: {remove_ego_lane: true}}  # RemoveRoadLane(the ego's lane)
actors:
  # yield_to_emergency_vehicle.py: `distance` behind, at the ego's speed + 25 km/h (AdaptiveConstantVelocityAgent)
  - {behaviour: emergency_vehicle, distance: $distance, speed_over_ego: 6.94}
flags: {timeout_scenario: true}
