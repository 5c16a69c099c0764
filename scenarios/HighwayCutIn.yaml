type: HighwayCutIn
summary: >
  On the motorway, a vehicle coming up the on-ramp keeps pace with the ego and cuts into its lane
  just ahead of it.
road: {template: highway, lanes: 2, speed_limit: 25.0, ramp_speed_limit: 20.0, weave_length: 150, ego_on: main, ego_lane: 0}
background: {vehicles_per_hour: 200}
actors:
  - behaviour: cut_in
    mode: sync
    direction: right
    lateral: 3.5
    lead: 9.0
    distance: 45
    speed: 12.0
    duration: 3.0
flags: {timeout_scenario: true}
