type: InvadingTurn
summary: >
  In a bend of a two-lane road, a continuous oncoming flow, pushed over by cones on its edge,
  cuts into the ego's lane; the ego must keep to the right edge of its lane to let it by.
road: {template: road, lanes: 1, opposite_lanes: 1, speed_limit: 11.1, curve_radius: 45}
background: {activity: {remove_ego_lane: true, opposite: false}}  # RemoveRoadLane; ChangeOppositeBehavior(active=False)
actors:
  # invading_turn.py: InvadingActorFlow from distance + 30 m to the trigger, every 40 m, at the
  # speed limit, offset + w/2 - 0.7 m over; cones every 5 m over half the distance
  - {behaviour: invading_flow, lane: road_back_0, offset: $offset, distance: $distance, gap: 40}
flags: {timeout_scenario: true}
